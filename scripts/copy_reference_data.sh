#!/usr/bin/env bash
# Refreshes tests/reference/ from the team's shared data folder (given as the argument): the
# results computed by OpenSim 4.6, SciPy, Pinocchio and the thesis author's DMP code that the
# tests compare with, plus OpenSim's example models and trials. The tests read only these
# copies, so a clone needs nothing beside it. Run by hand when the references change; the
# list below is every file the suite reads (found by tracing a full ctest run), with each
# folder's README, which says how its numbers were produced.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -eq 1 ] || { echo "usage: scripts/copy_reference_data.sh SHARED_DATA_FOLDER" >&2; exit 2; }
src="$1/reference"
dst="$here/tests/reference"
[ -d "$src" ] || { echo "copy_reference_data: error: no reference folder at $src" >&2; exit 2; }

copy() {  # copy PATH...: files or whole folders, relative to the reference folder
  for p in "$@"; do
    mkdir -p "$dst/$(dirname "$p")"
    cp -r "$src/$p" "$dst/$(dirname "$p")/"
  done
}

copy opensim-4.6/README.md opensim-4.6/TIMINGS.md opensim-4.6/arm26 \
  opensim-4.6/mobl/models_info.md opensim-4.6/mobl/inputs opensim-4.6/mobl/IK_as_given \
  opensim-4.6/mobl/ID_exclude_muscles opensim-4.6/mobl/ID_exclude_all_model_forces \
  opensim-4.6/mobl/SO_phys opensim-4.6/mobl/SO_nonphys \
  opensim-4.6/mobl/millard_curves.csv opensim-4.6/mobl/millard_equilibrium.csv \
  opensim-4.6/mobl/moment_arms_seed1.csv opensim-4.6/mobl/synthetic_markers.trc \
  opensim-4.6/mobl/synthetic_motion.mot opensim-4.6/mobl/synthetic_motion_radians.mot
copy pinocchio-sawyer
copy lai-dmp/README.md lai-dmp/learn_pos.csv lai-dmp/cases
scipy=(README.md butter_lowpass_4hz_coefficients.csv fft_features.csv segments.csv stats_inputs.csv
  stats_results.csv welch_features.csv)
for t in 1 2 3; do
  scipy+=(signal_trial$t.csv rectified_trial$t.csv envelope_trial$t.csv envelope_trimmed_trial$t.csv
    fft_magnitude_trial$t.csv rms_trial$t.csv welch_psd_trial$t.csv welch_psd_gauss_trial$t.csv
    welch_psd_gauss_matlablike_trial$t.csv)
done
copy "${scipy[@]/#/scipy-emg/}"
# OpenSim's own example models and trials (opensim-models collection) with OpenSim 4.6's results.
copy opensim-models/README.md opensim-models/gait10_pipeline.py opensim-models/model_reference.py \
  opensim-models/gait10dof18musc opensim-models/rajagopal2016/Rajagopal2016.osim \
  opensim-models/rajagopal2016/poses_seed7 opensim-models/rajagopal2016/pipeline_walk \
  opensim-models/rajagopal_pipeline.py
rm -f "$dst/opensim-models/gait10dof18musc/opensim.log"
chmod -R u+w "$dst"
echo "copy_reference_data: tests/reference refreshed from $src" >&2
