#!/usr/bin/env bash
# Builds the Python package the way a user installs it — `pip install .` into a fresh venv, with
# scikit-build-core and pybind11 from PyPI — and runs the pytest suite against that installed
# package instead of the CMake tree's build/python (the command-line tools the tests compare
# with still come from build/). Needs PyPI; takes about as long as a C++ build (5-10 min).
#
#   scripts/check_wheel.sh [VENV_DIR]        (default: a temporary folder, removed afterwards)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
scripts/setup.sh msk_tools
venv="${1:-}"
if [ -z "$venv" ]; then
  venv="$(mktemp -d)/venv"
  trap 'rm -rf "$(dirname "$venv")"' EXIT
fi
python3 -m venv "$venv"
"$venv/bin/pip" install -q . pytest pandas  # pandas: Table.to_pandas is tested too
cd "$(mktemp -d)"  # not the source tree: `import msk` must find the installed package
"$venv/bin/python" -c "import msk, phri; print('installed', msk.__file__, phri.__file__)"
MSK_SOURCE_DIR="$here" MSK_BINARY_DIR="$here/build" "$venv/bin/python" -m pytest -q -p no:cacheprovider "$here/python/tests"
