#!/usr/bin/env bash
# How the coordinate low-pass cutoff affects msk-trial's ID and SO on simulated 1 mm-noise
# trials (docs/coupled_trial.md): 3 reach directions x 2 Fitts distances x 5 seeds, each
# analysed at 1.5, 2, 2.5 and 3 Hz and with per-coordinate cutoffs by residual analysis (auto).
# Prints one Markdown row per trial (worst ID error in % of range / worst SO correlation) and
# the number of trials meeting both acceptance figures per cutoff. Needs a build (scripts/setup.sh).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$here/build/apps"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cutoffs=(auto 1.5 2 2.5 3)
declare -A passed
for c in "${cutoffs[@]}"; do passed[$c]=0; done
trials=0
echo "| direction | distance | seed | $(printf '%s Hz | ' "${cutoffs[@]}")"
echo "|---|---|---|$(printf -- '---|%.0s' "${cutoffs[@]}")"
for dir in 90 0 180; do
  for d in 0.12 0.18; do
    for seed in 1 2 3 4 5; do
      "$bin/phri-sim" -q --model "$here/models/mobl_arms/MOBL_ARMS_41.osim" --robot "$here/models/sawyer/sawyer.urdf" \
        --handle "$here/models/sawyer/handle.json" --distance "$d" --direction "$dir" --seed "$seed" -o "$work/trial"
      trials=$((trials + 1))
      row="| $dir | $d | $seed |"
      for c in "${cutoffs[@]}"; do
        "$bin/msk-trial" -q --manifest "$work/trial/trial.json" --lowpass "$c" -o "$work/out"
        id=$(sed -n 's/.*ID RMS error.*worst \([0-9.]*\) %.*/\1/p' "$work/out/report.md")
        so=$(sed -n 's/.*SO activations.*worst \(-\{0,1\}[0-9.]*\).*/\1/p' "$work/out/report.md")
        row="$row $id / $so |"
        if awk -v i="$id" -v s="$so" 'BEGIN { exit !(i <= 2 && s >= 0.95) }'; then passed[$c]=$((passed[$c] + 1)); fi
      done
      echo "$row"
    done
  done
done
echo
for c in "${cutoffs[@]}"; do echo "cutoff $c: ID <= 2 % and SO >= 0.95 in ${passed[$c]} of $trials trials"; done
