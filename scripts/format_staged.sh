#!/usr/bin/env bash
# The pre-commit hook's formatter: git clang-format on the staged lines only (.clang-format).
# Fails when it reformatted something (the changes are left in the working tree to review).
set -euo pipefail
fmt=$(command -v git-clang-format-14 || command -v git-clang-format || true)
if [ -z "$fmt" ]; then
  echo "format_staged.sh: git-clang-format not found (apt install clang-format-14)" >&2
  exit 1
fi
out=$("$fmt" --binary "$(command -v clang-format-14 || command -v clang-format)" --staged 2>&1) || true
case "$out" in
  *"no modified files"*|*"did not modify any files"*) exit 0 ;;
  *) echo "$out"; exit 1 ;;
esac
