#!/usr/bin/env bash
# Regenerates the type stubs of the extension modules (python/msk/_msk.pyi, python/phri/_phri.pyi)
# from the built modules' signatures and docstrings, with pybind11-stubgen from PyPI in .venv.
# Run after changing the bindings; python/tests/test_stubs.py fails while the stubs lag behind.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
MSK_VENV_PACKAGES="pybind11-stubgen numpy" scripts/setup.sh _msk _phri
out="$(mktemp -d)"
for module in msk._msk phri._phri; do
  PYTHONPATH=build/python .venv/bin/pybind11-stubgen "$module" --numpy-array-remove-parameters -o "$out"
done
cp "$out/msk/_msk.pyi" python/msk/_msk.pyi
cp "$out/phri/_phri.pyi" python/phri/_phri.pyi
rm -rf "$out"
echo "wrote python/msk/_msk.pyi and python/phri/_phri.pyi"
