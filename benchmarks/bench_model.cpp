// Loading MoBL-ARMS and forward kinematics per frame. OpenSim 4.6 on this machine: 56 ms to
// load, and 31 ms to build its Simbody system, which libmsk does not need
// (reference/opensim-4.6/TIMINGS.md).
#include <benchmark/benchmark.h>

#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"

namespace {
const std::string kMobl = std::string(MSK_SOURCE_DIR) + "/models/mobl_arms/MOBL_ARMS_41.osim";

void BM_LoadMobl(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(msk::ReadOsim(kMobl));
}
BENCHMARK(BM_LoadMobl)->Unit(benchmark::kMillisecond);

void BM_MarkerKinematics(benchmark::State& state) {
  const msk::Model model = msk::ReadOsim(kMobl);
  msk::KinematicsWorkspace ws(model);
  Eigen::VectorXd q = model.DefaultCoordinates();
  Eigen::Matrix3Xd p(3, model.markers.size());
  double t = 0;
  for (auto _ : state) {
    q[model.GetCoordinate("elbow_flexion")] = 1.0 + 0.1 * std::sin(t += 0.01);
    msk::ApplyCouplers(model, q);
    msk::CalcBodyPoses(model, ws, q);
    msk::CalcMarkerPositions(model, ws, p);
    benchmark::DoNotOptimize(p.data());
  }
}
BENCHMARK(BM_MarkerKinematics)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
