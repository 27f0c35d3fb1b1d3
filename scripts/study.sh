#!/usr/bin/env bash
# Runs a whole study (a folder with study.yaml: `phri-sim study` writes one; docs/study.md)
# through workflow/Snakefile on this machine, or on SLURM with --slurm:
#   scripts/study.sh STUDY_DIR [--cores N] [--results DIR] [--slurm] [SNAKEMAKE_ARGS...]
# Resumable: run it again after an interruption and only the missing outputs are made. A trial
# that fails is recorded and the rest goes on; the run then exits non-zero and the report
# (RESULTS/report/index.md) names the trial and the error.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: scripts/study.sh STUDY_DIR [--cores N] [--results DIR] [--slurm] [SNAKEMAKE_ARGS...]" >&2; exit 2; }
study="$(cd "$1" && pwd)"
shift
[ -f "$study/study.yaml" ] || { echo "study: error: $study/study.yaml: no study manifest" >&2; exit 2; }
cores="$(nproc)"
results="$study/results"
slurm=0
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --cores) cores="$2"; shift 2 ;;
    --results) mkdir -p "$2"; results="$(cd "$2" && pwd)"; shift 2 ;;
    --slurm) slurm=1; shift ;;
    *) extra+=("$1"); shift ;;
  esac
done
# The tools ($MSK_BIN, default build/apps) and Snakemake (idempotent: nothing is done when they are there).
bin="${MSK_BIN:-$here/build/apps}"
if [ ! -x "$bin/msk-trial" ] || [ ! -x "$here/.venv-workflow/bin/snakemake" ] || [ "$slurm" = 1 ]; then
  MSK_WORKFLOW=1 MSK_WORKFLOW_SLURM="$slurm" "$here/scripts/setup.sh" msk_tools >&2
fi
mkdir -p "$results"
args=(-s "$here/workflow/Snakefile" --directory "$results"
  --config "study=$study" "results=$results" "bin=$bin" python=/usr/bin/python3
  --keep-going --rerun-incomplete)
if [ "$slurm" = 1 ]; then
  args+=(--workflow-profile "$here/workflow/profiles/slurm")
else
  args+=(--cores "$cores")
fi
exec "$here/.venv-workflow/bin/snakemake" "${args[@]}" "${extra[@]}"
