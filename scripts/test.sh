#!/usr/bin/env bash
# Sets up (packages + build), then runs the default CTest suite. Non-zero exit on any failure.
# Extra arguments go to ctest, e.g. scripts/test.sh -L conformance.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The study workflow's tests need Snakemake and its SLURM plugin (.venv-workflow).
MSK_WORKFLOW=1 MSK_WORKFLOW_SLURM=1 "$here/scripts/setup.sh"
cd "$here/build"
if [ $# -eq 0 ]; then
  # Long conformance and benchmark runs carry their own labels and are left out by default.
  exclude="benchmark|long"
  # The workflow's cluster test (label slurm) needs a SLURM: start one on this machine when we
  # can (root and Debian's slurm-wlm, munge, MariaDB), else leave the test out and say why.
  if [ "${MSK_SLURM_TEST:-1}" = 1 ] && why=$("$here/scripts/slurm_local.sh" start 2>&1); then
    trap '"$here/scripts/slurm_local.sh" stop >/dev/null 2>&1 || true' EXIT
    echo "test: ${why##*$'\n'}; the slurm-labelled test runs on it" >&2
  else
    echo "test: the SLURM test (label slurm) is SKIPPED: ${why:-MSK_SLURM_TEST=0}" | tail -1 >&2
    exclude="$exclude|slurm"
  fi
  set -- -LE "$exclude"
fi
ctest --output-on-failure --no-tests=error --parallel "$(nproc)" "$@"
