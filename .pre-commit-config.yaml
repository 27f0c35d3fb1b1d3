# pre-commit (PyPI, in the venv scripts/setup.sh makes: .venv/bin/pre-commit install).
# Every hook is local and uses Debian's tools, so nothing is downloaded.
repos:
  - repo: local
    hooks:
      # Formats only the lines the commit changes (git clang-format), to .clang-format's style;
      # the hook fails when it changed something, so that the formatted lines are reviewed and
      # staged again.
      - id: clang-format-changed-lines
        name: clang-format (changed lines)
        language: system
        entry: scripts/format_staged.sh
        pass_filenames: false
        types_or: [c++]
      - id: trailing-whitespace
        name: no trailing whitespace
        language: pygrep
        entry: '[ \t]+$'
        exclude: '^(tests/reference|data|models)/'
      # The module graph (cmake/ModuleLayering.cmake) is checked by every configure; this
      # runs it before the commit, on a scratch configure of the libraries alone.
      - id: module-layering
        name: module layering
        language: system
        entry: scripts/check_layering.sh
        pass_filenames: false
        files: '^(libmsk|libphri|libtrial)/'
