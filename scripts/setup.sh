#!/usr/bin/env bash
# Installs the Debian packages the toolkit needs (only those missing), then configures and
# builds into build/ (everything, or the targets given as arguments). Idempotent; works as
# root, or with sudo when not root.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

packages=(build-essential cmake ninja-build pkg-config git
  libsimbody-dev libeigen3-dev coinor-libipopt-dev liburdfdom-dev libassimp-dev
  libcli11-dev catch2 libtinyxml2-dev nlohmann-json3-dev libbenchmark-dev
  zlib1g-dev libjs-three chromium fonts-dejavu-core python3-yaml python3-matplotlib
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-venv)
# zlib reads OpenSim's compressed .vtp meshes; libjs-three is the three.js msk-view's page inlines;
# Chromium (headless) is the browser the viewer's test draws that page in; PyYAML and matplotlib
# are the study workflow's (its report's figures).
# pybind11 and Python's headers build the Python package (python/); NumPy and pytest run its tests,
# and pandas the test of its optional DataFrames (Table.to_pandas).
# Callers may ask for more (demo.sh: python3-matplotlib for the report's plots).
read -r -a extra <<< "${MSK_EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# MSK_VENV_PACKAGES="pkg ...": PyPI packages for the scripts and developer tools, into .venv
# (e.g. pre-commit, with MSK_EXTRA_PACKAGES="clang-format-14 python3-venv"; README, "Developing").
# The libraries and tools never need it.
if [ -n "${MSK_VENV_PACKAGES:-}" ]; then
  [ -x .venv/bin/pip ] || python3 -m venv .venv
  read -r -a venv_packages <<< "$MSK_VENV_PACKAGES"
  .venv/bin/pip install -q "${venv_packages[@]}"
fi

# The study workflow's Snakemake (workflow/Snakefile, scripts/study.sh), from PyPI into
# .venv-workflow over Debian's Python and its packages (PyYAML, matplotlib). MSK_WORKFLOW=0 skips
# it; MSK_WORKFLOW_SLURM=1 adds the SLURM executor plugin.
if [ "${MSK_WORKFLOW:-1}" = 1 ]; then
  venv="$here/.venv-workflow"
  [ -x "$venv/bin/pip" ] || /usr/bin/python3 -m venv --system-site-packages "$venv"
  want=("snakemake>=8,<10")
  [ "${MSK_WORKFLOW_SLURM:-0}" = 1 ] && want+=("snakemake-executor-plugin-slurm")
  if ! "$venv/bin/python" -c "import snakemake" 2>/dev/null || { [ "${MSK_WORKFLOW_SLURM:-0}" = 1 ] && ! "$venv/bin/python" -c "import snakemake_executor_plugin_slurm" 2>/dev/null; }; then
    echo "setup: installing ${want[*]} into .venv-workflow" >&2
    "$venv/bin/pip" install -q "${want[@]}"
  fi
fi

# MSK_SETUP_NO_BUILD=1: packages only (scripts/fuzz.sh builds its own tree).
[ "${MSK_SETUP_NO_BUILD:-0}" = 1 ] && exit 0

build_type="${MSK_BUILD_TYPE:-Release}"
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$build_type" ${MSK_CMAKE_ARGS:-}
fi
# Arguments, if any, are the targets to build (demo.sh: msk_tools); else everything.
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build --parallel "$(nproc)" "${targets[@]}"
