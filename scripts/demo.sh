#!/usr/bin/env bash
# Sets up (packages + build), then runs the most complete pipeline on the bundled model and
# data, writing into out/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
cd "$here"
mkdir -p out
bin=build/apps
data=data/arm26_tutorial
"$bin/msk-convert" --markers "$data/arm26_elbow_flex.trc" --units m -o out/arm26_elbow_flex_m.trc
"$bin/msk-convert" --coordinates "$data/InverseKinematics/arm26_InverseKinematics.mot" -o out/arm26_ik.mot
# Forward kinematics of OpenSim's IK solution: where the model's markers were at each frame.
"$bin/msk-fk" --model models/arm26/arm26.osim --coordinates "$data/InverseKinematics/arm26_InverseKinematics.mot" \
  -o out/arm26_fk_markers.trc --bodies out/arm26_fk_bodies.sto
echo "demo: outputs in out/: $(ls out | tr '\n' ' ')"
