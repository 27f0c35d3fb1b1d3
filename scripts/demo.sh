#!/usr/bin/env bash
# Sets up (packages + build), then runs the analysis pipelines on the bundled models and data,
# writing into out/: arm26 markers -> IK -> ID -> muscle lengths/moment arms -> static
# optimisation (OpenSim's tutorial, 6 Hz filter); the Sawyer arm pushed under admittance
# control -> its endpoint path; a participant's grip calibration session (msk-emg session); a
# simulated coupled arm/robot trial analysed end to end (msk-trial) with FDP/EDC from that
# calibration, and the reach's intent inferred by pHRIP trained on 12 simulated trials. The IP
# vs pHRIP comparison is `build/apps/phri-mp evaluate -o DIR` (about 1 min; docs/intent_evaluation.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The tools it runs only (scripts/test.sh builds the tests; `setup.sh msk_tools` builds every
# tool), and matplotlib for the trial report's plots; not the study workflow's Snakemake (MSK_WORKFLOW=0).
MSK_WORKFLOW=0 MSK_EXTRA_PACKAGES="python3-matplotlib" "$here/scripts/setup.sh" msk-ik msk-id msk-fk msk-ma msk-so phri-robot msk-model \
  phri-sim phri-mp msk-emg msk-trial msk-view
cd "$here"
mkdir -p out
bin=build/apps
data=data/arm26_tutorial
# Musculoskeletal: inverse kinematics from the tutorial's markers, then inverse dynamics.
"$bin/msk-ik" --setup "$data/InverseKinematics/arm26_Setup_InverseKinematics.xml" --model models/arm26/arm26.osim \
  --markers "$data/arm26_elbow_flex.trc" -o out/arm26_ik.mot
"$bin/msk-id" --model models/arm26/arm26.osim --coordinates out/arm26_ik.mot --lowpass 6 -o out/arm26_id.sto
"$bin/msk-fk" --model models/arm26/arm26.osim --coordinates out/arm26_ik.mot -o out/arm26_fk_markers.trc
# Muscles: lengths, moment arms and fibre states at 20 % activation, then activations and forces.
"$bin/msk-ma" --model models/arm26/arm26.osim --coordinates out/arm26_ik.mot --activation 0.2 -o out/arm26_ma
"$bin/msk-so" --model models/arm26/arm26.osim --coordinates out/arm26_ik.mot --lowpass 6 --objective opensim -o out/arm26_so
# Robot: a 1 s, 4 N push on the Sawyer endpoint under admittance control, and the endpoint path.
cat > out/push.sto <<'STO'
push
version=1
nRows=2
nColumns=4
inDegrees=no
endheader
time	fx	fy	fz
0	4	-2	0
1	4	-2	0
STO
"$bin/phri-robot" admittance --robot models/sawyer/sawyer.urdf --initial 0 -0.9 0 1.8 0 0.6 0 --forces out/push.sto \
  -o out/sawyer_joints.sto
"$bin/phri-robot" fk --robot models/sawyer/sawyer.urdf --joints out/sawyer_joints.sto -o out/sawyer_endpoint.sto
# The participant's arm: the thesis' 5-DoF experiment model made from MoBL-ARMS, scaled to a
# 0.31 m humerus and a 0.27 m forearm, de Leva masses for 75 kg, unused muscles removed; then
# written by OpenSim's rules (docs/scaling.md) and used as it is by the trials below.
"$bin/msk-model" thesis-arm --model models/mobl_arms/MOBL_ARMS_41.osim --humerus 0.31 --forearm 0.27 --body-mass 75 \
  -o out/participant_arm.osim
# Intent model: pHRIP trained on 12 simulated trials, 180 mm reaches to three targets (45°,
# 90°, 135°) by four people (Fitts intercepts 0.7-1.0 s).
sim=("$bin/phri-sim" -q --model out/participant_arm.osim --arm-model as-given --robot models/sawyer/sawyer.urdf
  --handle models/sawyer/handle.json)
demos=()
for direction in 45 90 135; do
  for a in 0.7 0.8 0.9 1.0; do
    "${sim[@]}" --distance 0.18 --direction "$direction" --fitts-a "$a" --seed $((${#demos[@]} + 2)) -o "out/intent_demos/d${direction}_a$a"
    demos+=("out/intent_demos/d${direction}_a$a/trial.json")
  done
done
"$bin/phri-mp" train --trials "$(IFS=,; echo "${demos[*]}")" -o out/intent_model.json
# The participant's grip calibration session (thesis §5.3): 12 isometric and 6 exercise trials
# of raw FDP/EDC sEMG and grip force, calibrated into the grip model and the normalisation
# ranges the trial's FDP/EDC activation comes from (docs/grip_study.md).
"$bin/phri-sim" -q grip-session --participant P01 --seed 1 -o out/grip_session
"$bin/msk-emg" session --manifest out/grip_session/session.json -o out/grip_calibration
# The coupled trial: simulate the participant's arm holding the Sawyer handle in a 180 mm Fitts
# reach (1 mm marker noise, the sEMG on this participant's electrodes), then analyse it end to
# end — FDP/EDC per frame from the trial's own FDP through the calibration, the intent inferred
# from the first 30 % of the reach — and print the report's checks.
"${sim[@]}" --distance 0.18 --width 0.0375 --marker-noise 0.001 --participant out/grip_session/truth.json -o out/trial
"$bin/msk-trial" --manifest out/trial/trial.json --intent-model out/intent_model.json --grip-calibration out/grip_calibration/grip_model.json \
  -o out/trial_analysis
sed -n '/^## Intent/,/^## Checks/p' out/trial_analysis/report.md | sed '$d'
sed -n '/^## Checks/,$p' out/trial_analysis/report.md
# See the trial: one animated glTF (bones, muscles coloured by SO's activations, markers, the
# hand's load, the robot and its handle) and a page that plays it in any browser, offline
# (docs/viewer.md); with Chromium there (scripts/setup.sh installs it), a still at mid-reach.
"$bin/msk-view" --trial out/trial/trial.json --analysis out/trial_analysis -o out/trial_view/trial.glb \
  --html out/trial_view/viewer.html 2>&1 | grep -v "warning: " || true
if [ -x /usr/bin/chromium ]; then
  scripts/screenshot_viewer.sh out/trial_view/viewer.html out/trial_view/mid_reach.png 0.5
fi
# Plots into the report when matplotlib is there (Python is never needed by the tools).
# The Debian python3 has it after set-up; a python3 earlier on PATH (pyenv, conda) may not.
for py in python3 /usr/bin/python3; do
  if "$py" -c "import matplotlib" 2>/dev/null; then
    "$py" scripts/plot_trial.py out/trial out/trial_analysis
    "$py" scripts/plot_grip_session.py out/grip_session out/grip_calibration
    break
  fi
done
echo "demo: outputs in out/: $(ls out | tr '\n' ' ')"
