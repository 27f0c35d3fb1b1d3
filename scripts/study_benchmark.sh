#!/usr/bin/env bash
# The study benchmark (issue 26): generates a 10-participant study (2 repetitions of the 3 × 3
# Fitts conditions and 4 reaches to each of 2 intent targets: 260 trials, 10 grip sessions) and
# times scripts/study.sh on it with the given cores. Prints the seconds of each phase.
#   scripts/study_benchmark.sh [CORES] [FOLDER]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cores="${1:-2}"
dir="${2:-$(mktemp -d)}"
bin="${MSK_BIN:-$here/build/apps}"
rm -rf "$dir/study"
t0=$(date +%s.%N)
"$bin/phri-sim" -q study --participants 10 --mobl "$here/models/mobl_arms/MOBL_ARMS_41.osim" --robot "$here/models/sawyer/sawyer.urdf" \
  --handle "$here/models/sawyer/handle.json" -o "$dir/study"
t1=$(date +%s.%N)
"$here/scripts/study.sh" "$dir/study" --cores "$cores" --quiet rules >/dev/null 2>"$dir/study.log" || { tail -20 "$dir/study.log" >&2; exit 1; }
t2=$(date +%s.%N)
trials=$(tail -n +2 "$dir/study/results/cohort/trials.csv" | wc -l)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v n="$cores" -v t="$trials" -v r="$dir/study/results/report/index.md" \
  'BEGIN { printf "study benchmark: generate %.1f s; workflow %.1f s on %s cores (%s trials, 10 participants); report %s\n", b - a, c - b, n, t, r }'
