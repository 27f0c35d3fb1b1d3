// Per-frame cost of marker IK and inverse dynamics on MoBL-ARMS 4.1. OpenSim 4.6 on this
// machine (reference/opensim-4.6/TIMINGS.md): IK 22 ms per frame at accuracy 1e-5 (46 ms at
// 1e-8), ID 0.86 ms per frame; scripts/bench_opensim.py times both tools side by side.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "msk/id/inverse_dynamics.hpp"
#include "msk/ik/marker_ik.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/pipeline/frame_pipeline.hpp"
#include "msk/so/static_optimization.hpp"

namespace {
const std::string kMobl = std::string(MSK_SOURCE_DIR) + "/models/mobl_arms/MOBL_ARMS_41.osim";

// The synthetic reach of reference/opensim-4.6/mobl/README.md: centre + amplitude sin(2πft + φ).
Eigen::VectorXd Pose(const msk::Model& m, double t) {
  struct S {
    const char* name;
    double centre, amplitude, f, phase;
    bool degrees;
  };
  const S s[] = {{"elv_angle", 40, 30, 0.5, 0, true},      {"shoulder_elv", 60, 25, 0.7, 0.3, true}, {"shoulder_rot", 10, 30, 0.9, 0.6, true},
                 {"elbow_flexion", 60, 35, 1.1, 0.9, true}, {"pro_sup", 0, 40, 0.6, 1.2, true},       {"deviation", 5, 8, 1.3, 1.5, true},
                 {"flexion", 0, 30, 0.8, 1.8, true}};
  Eigen::VectorXd q = m.DefaultCoordinates();
  for (const S& x : s) q[m.GetCoordinate(x.name)] = (x.centre + x.amplitude * std::sin(2 * M_PI * x.f * t + x.phase)) * M_PI / 180;
  msk::ApplyCouplers(m, q);
  return q;
}

// The model's markers along the synthetic reach: 200 frames at 100 Hz.
std::vector<Eigen::Matrix3Xd> MarkerFrames(const msk::Model& model) {
  msk::KinematicsWorkspace ws(model);
  std::vector<Eigen::Matrix3Xd> frames;
  for (int f = 0; f < 200; ++f) {
    Eigen::Matrix3Xd p(3, model.markers.size());
    msk::CalcBodyPoses(model, ws, Pose(model, 0.01 * f));
    msk::CalcMarkerPositions(model, ws, p);
    frames.push_back(p);
  }
  return frames;
}

void BM_MarkerIkFrame(benchmark::State& state) {
  const msk::Model model = msk::ReadOsim(kMobl);
  std::vector<msk::IkMarkerTask> tasks;
  for (int k = 0; k < static_cast<int>(model.markers.size()); ++k) tasks.push_back({k, 1.0});
  msk::MarkerIk ik(model, tasks);
  // 200 frames of markers at 100 Hz, solved in order with warm starts, as msk-ik does.
  const std::vector<Eigen::Matrix3Xd> frames = MarkerFrames(model);
  Eigen::VectorXd q = Pose(model, 0);
  size_t f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.Solve(frames[f], q).rms_error);
    f = (f + 1) % frames.size();
    if (f == 0) q = Pose(model, 0);
  }
}
BENCHMARK(BM_MarkerIkFrame)->Unit(benchmark::kMicrosecond);

void BM_InverseDynamicsFrame(benchmark::State& state) {
  const msk::Model model = msk::ReadOsim(kMobl);
  msk::InverseDynamics id(model);
  const Eigen::VectorXd q = Pose(model, 0.37), u = Eigen::VectorXd::Constant(model.num_coordinates(), 0.2),
                        a = Eigen::VectorXd::Constant(model.num_coordinates(), -0.5);
  msk::AppliedLoad hand;
  hand.body = model.GetBody("hand");
  hand.force = Eigen::Vector3d(0, -20, 0);
  std::vector<msk::AppliedLoad> loads{hand};
  Eigen::VectorXd tau(model.num_coordinates());
  for (auto _ : state) {
    id.Calc(q, u, a, loads, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_InverseDynamicsFrame)->Unit(benchmark::kMicrosecond);

// All 50 MTU lengths and the 50 x 7 moment-arm matrix at one pose (OpenSim 4.6: ~105 ms per pose
// with computeMomentArm, 3.8 ms for the lengths alone; TIMINGS.md).
// Arg 0: as SO uses them (analytic where no wrap is active); 1: central differences throughout.
void BM_LengthsAndMomentArmsPerPose(benchmark::State& state) {
  const msk::Model model = msk::ReadOsim(kMobl);
  std::vector<const msk::PathDescription*> paths;
  for (const auto& m : model.muscles) paths.push_back(&m.path);
  std::vector<int> coords;
  for (const char* n : {"elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion"}) coords.push_back(model.GetCoordinate(n));
  msk::PathWorkspace ws(model);
  Eigen::VectorXd L(50);
  Eigen::MatrixXd R(50, 7);
  int f = 0;
  for (auto _ : state) {
    const Eigen::VectorXd q = Pose(model, 0.01 * (f++ % 200));
    if (state.range(0) == 0) msk::CalcLengthsAndMomentArms(model, paths, q, coords, ws, L, R);
    else msk::CalcLengthsAndMomentArmsByDifferences(model, paths, q, coords, ws, L, R);
    benchmark::DoNotOptimize(R.data());
  }
}
BENCHMARK(BM_LengthsAndMomentArmsPerPose)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The same on gait10dof18musc (18 muscles of points, no wraps: every moment arm analytic), along
// its walk's range of poses (a sweep through the coordinates' ranges). Arg as above.
void BM_LengthsAndMomentArmsGait(benchmark::State& state) {
  const msk::Model model = msk::ReadOsim(std::string(MSK_SOURCE_DIR) + "/tests/reference/opensim-models/gait10dof18musc/subject01.osim");
  std::vector<const msk::PathDescription*> paths;
  for (const auto& m : model.muscles) paths.push_back(&m.path);
  const std::vector<int> coords = model.IndependentCoordinates();
  msk::PathWorkspace ws(model);
  Eigen::VectorXd L(static_cast<Eigen::Index>(paths.size()));
  Eigen::MatrixXd R(static_cast<Eigen::Index>(paths.size()), static_cast<Eigen::Index>(coords.size()));
  int f = 0;
  for (auto _ : state) {
    Eigen::VectorXd q = model.DefaultCoordinates();
    const double s = 0.5 + 0.4 * std::sin(0.05 * f++);
    for (int i = 0; i < model.num_coordinates(); ++i) {
      const msk::Coordinate& c = model.coordinates[static_cast<size_t>(i)];
      q[i] = std::max(c.range_min, -1.0) + s * (std::min(c.range_max, 1.0) - std::max(c.range_min, -1.0));
    }
    if (state.range(0) == 0) msk::CalcLengthsAndMomentArms(model, paths, q, coords, ws, L, R);
    else msk::CalcLengthsAndMomentArmsByDifferences(model, paths, q, coords, ws, L, R);
    benchmark::DoNotOptimize(R.data());
  }
}
BENCHMARK(BM_LengthsAndMomentArmsGait)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
// One frame of static optimisation on the free-thorax model with thorax reserves: moment arms,
// forces, coupler projection and the solve (ID excluded). Arg 0: dense fast path; 1: Ipopt only.
void BM_StaticOptimizationFrame(benchmark::State& state) {
  const msk::Model model = msk::ReadOsim(kMobl);
  msk::StaticOptimizationOptions o;
  o.force_model = msk::SoForceModel::kIdeal;
  o.dense_fast_path = state.range(0) == 0;
  for (const char* c : {"r_x", "r_y", "r_z", "t_x", "t_y", "t_z"}) o.reserves.push_back({model.GetCoordinate(c), 100.0});
  msk::StaticOptimizer so(model, o);
  msk::InverseDynamics id(model);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(model.num_coordinates(), 0.2), a = Eigen::VectorXd::Constant(model.num_coordinates(), 0.5);
  Eigen::VectorXd tau(model.num_coordinates());
  msk::SoFrameResult r;
  int f = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const Eigen::VectorXd q = Pose(model, 0.01 * (f++ % 200));
    id.UpdateKinematics(q);
    id.Calc(q, u, a, {}, tau);
    state.ResumeTiming();
    so.Solve(q, u, tau, {}, r);
    benchmark::DoNotOptimize(r.activation.data());
  }
}
BENCHMARK(BM_StaticOptimizationFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The streaming pipeline, one marker frame in: IK (warm) + derivatives + ID with a hand load +
// lengths, moment arms and SO, over the synthetic reach at 100 Hz. Arg 0: every muscle free;
// 1: the eight FDP/EDC grip muscles held at 0.05 (the grip override), which leaves some frames
// without a solution inside the bounds (their wrist torques need more of those muscles): the
// dense path proves them infeasible and reports them failed with the least-squares compromise;
// ipopt_fraction counts the frames it could not prove and left to Ipopt. docs/architecture.md.
void BM_FramePipeline(benchmark::State& state) {
  const msk::Model model = msk::ReadOsim(kMobl);
  std::vector<msk::IkMarkerTask> tasks;
  for (int k = 0; k < static_cast<int>(model.markers.size()); ++k) tasks.push_back({k, 1.0});
  msk::FramePipelineOptions o;
  o.so.force_model = msk::SoForceModel::kIdeal;
  for (const char* c : {"r_x", "r_y", "r_z", "t_x", "t_y", "t_z"}) o.so.reserves.push_back({model.GetCoordinate(c), 100.0});
  msk::FramePipeline pipeline(model, tasks, o);
  Eigen::VectorXd held = Eigen::VectorXd::Constant(pipeline.static_optimizer().num_actuators(), std::nan(""));
  const auto& names = pipeline.actuator_names();
  if (state.range(0) == 1)
    for (const char* m : {"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"})
      held[std::find(names.begin(), names.end(), m) - names.begin()] = 0.05;
  const std::vector<Eigen::Matrix3Xd> frames = MarkerFrames(model);
  std::vector<msk::AppliedLoad> loads(1);
  loads[0].body = model.GetBody("hand");
  loads[0].force = Eigen::Vector3d(0, -20, 0);
  pipeline.Reset(Pose(model, 0));
  size_t f = 0;
  double ipopt = 0, outputs = 0;
  for (auto _ : state) {
    const msk::FrameOutput& out = pipeline.Step(0.01 * static_cast<double>(f), frames[f], loads, held);
    benchmark::DoNotOptimize(out.tau.data());
    outputs += out.ready;
    ipopt += out.ready && std::string(out.so.solver) == "ipopt";
    f = (f + 1) % frames.size();
    if (f == 0) pipeline.Reset(Pose(model, 0));
  }
  state.counters["ipopt_fraction"] = outputs > 0 ? ipopt / outputs : 0;  // frames the dense path could not solve
}
BENCHMARK(BM_FramePipeline)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
