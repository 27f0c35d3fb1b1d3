#!/usr/bin/env bash
# Sets up (packages + build), then runs the default CTest suite. Non-zero exit on any failure.
# Extra arguments go to ctest, e.g. scripts/test.sh -L conformance.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
cd "$here/build"
if [ $# -eq 0 ]; then
  # Long conformance and benchmark runs carry their own labels and are left out by default.
  set -- -LE "benchmark|long"
fi
ctest --output-on-failure --no-tests=error --parallel "$(nproc)" "$@"
