#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (clang, ASan + UBSan) into build-fuzz/ (or
# $MSK_FUZZ_BUILD, e.g. scripts/sanitize.sh's build-asan/) and runs each
# for SECONDS (default 60), seeded with the repository's own files. Prints executions, coverage
# and the outcome per harness; exits non-zero if any harness found a crash, a leak or a hang
# (the reproducer is left in <build>/findings/<harness>/).
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
seconds="${1:-60}"
shift || true

# clang and its fuzzer runtime come from Debian; the rest from setup.sh's list.
MSK_SETUP_NO_BUILD=1 MSK_EXTRA_PACKAGES="clang libclang-rt-14-dev ${MSK_EXTRA_PACKAGES:-}" scripts/setup.sh
B="${MSK_FUZZ_BUILD:-build-fuzz}"
if [ ! -f "$B/CMakeCache.txt" ]; then
  cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DMSK_FUZZ=ON \
    -DMSK_BUILD_TESTS=OFF -DMSK_BUILD_APPS=OFF -DMSK_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$B" --target msk_fuzzers --parallel "$(nproc)"

corpus() {  # corpus NAME FILE...: a fresh seed folder from repository files
  local d="$B/corpus/$1"
  shift
  rm -rf "$d" && mkdir -p "$d"
  for f in "$@"; do cp "$f" "$d/"; done
}
prefixed() {  # prefixed NAME BYTE FILE...: seeds whose first byte picks a reader
  local d="$B/corpus/$1" byte="$2"
  shift 2
  mkdir -p "$d"
  for f in "$@"; do { printf "\\x$(printf %02x "$byte")"; cat "$f"; } >"$d/$byte-$(basename "$f")"; done
}
R=tests/reference
corpus fuzz_trc data/arm26_tutorial/arm26_elbow_flex.trc $R/opensim-4.6/mobl/synthetic_markers.trc
corpus fuzz_storage data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot $R/opensim-4.6/mobl/inputs/hand_load.mot \
  $R/opensim-models/rajagopal2016/poses_seed7/poses.mot
corpus fuzz_csv tests/fixtures/assess/fitts_trials.csv tests/fixtures/assess/gpc_train.csv tests/fixtures/scipy/butter_designs.csv
corpus fuzz_osim models/arm26/arm26.osim $R/opensim-models/gait10dof18musc/subject01.osim
rm -rf "$B/corpus/fuzz_setup"
prefixed fuzz_setup 0 $R/opensim-4.6/mobl/inputs/hand_load_ExternalLoads.xml $R/opensim-models/gait10dof18musc/ExperimentalData/subject01_walk_grf.xml
prefixed fuzz_setup 1 data/arm26_tutorial/InverseKinematics/arm26_Setup_InverseKinematics.xml $R/opensim-models/gait10dof18musc/IK/walk_Setup_IK.xml
prefixed fuzz_setup 2 data/arm26_tutorial/InverseDynamics/arm26_Setup_InverseDynamics.xml $R/opensim-models/gait10dof18musc/ID/walk_Setup_ID.xml
prefixed fuzz_setup 3 $R/opensim-4.6/arm26/SO_physiological/arm26_Setup_StaticOptimization_used.xml $R/opensim-models/gait10dof18musc/osim46/walk_Setup_SO.xml
corpus fuzz_urdf models/sawyer/sawyer.urdf
corpus fuzz_vtp models/geometry/r_patella.vtp models/geometry/pisiform_lvs.vtp tests/fixtures/vtp/patella_binary_zlib.vtp tests/fixtures/vtp/patella_appended_raw.vtp \
  tests/fixtures/vtp/patella_appended_base64_zlib.vtp tests/fixtures/vtp/patella_strips.vtp tests/fixtures/vtp/patella_binary_zlib_uint64.vtp
rm -rf "$B/corpus/fuzz_json"
prefixed fuzz_json 0 models/sawyer/handle.json
prefixed fuzz_json 1 fuzz/seeds/phrip_model.json
prefixed fuzz_json 2 fuzz/seeds/grip_model.json
prefixed fuzz_json 3 fuzz/seeds/trial_manifest.json

harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(fuzz_trc fuzz_storage fuzz_csv fuzz_osim fuzz_setup fuzz_urdf fuzz_json fuzz_vtp)
failed=0
printf '%-14s %12s %8s %10s  %s\n' harness executions cov exec/s outcome
for h in "${harnesses[@]}"; do
  findings="$B/findings/$h"
  mkdir -p "$findings"
  log="$B/findings/$h.log"
  # 3 GiB address space per input, 20 s per input counts as a hang; leaks are errors.
  if "$B/fuzz/$h" "$B/corpus/$h" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3072 -max_len=262144 \
       -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1; then
    outcome=ok
  else
    outcome="FAILED (see $log)"
    failed=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  printf '%-14s %12s %8s %10s  %s\n' "$h" "$execs" "$cov" "$rate" "$outcome"
done
exit $failed
