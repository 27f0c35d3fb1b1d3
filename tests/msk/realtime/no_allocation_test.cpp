// libmsk's per-frame calls on MoBL-ARMS 4.1, warm (after a first frame has sized every buffer):
// how many heap allocations each makes (support/heap_allocations.hpp counts every one of the
// process). docs/architecture.md lists where each call stands.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "msk/id/inverse_dynamics.hpp"
#include "msk/ik/marker_ik.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/pipeline/frame_pipeline.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/so/static_optimization.hpp"
#include "support/heap_allocations.hpp"
#include "support/paths.hpp"

namespace {

// A pose along a smooth reach: elbow and shoulder elevation move with s in [0, 1].
Eigen::VectorXd Pose(const msk::Model& m, double s) {
  Eigen::VectorXd q = m.DefaultCoordinates();
  q[m.GetCoordinate("shoulder_elv")] = 0.6 + 0.4 * s;
  q[m.GetCoordinate("elbow_flexion")] = 0.5 + 0.8 * s;
  q[m.GetCoordinate("elv_angle")] = 0.7 - 0.2 * s;
  msk::ApplyCouplers(m, q);
  return q;
}

// Allocations per call of `frame(k)` over frames 1..10, after frame 0 has warmed it up.
template <class F>
double AllocationsPerWarmFrame(F&& frame) {
  frame(0);
  const long before = test::HeapAllocations();
  for (int k = 1; k <= 10; ++k) frame(k);
  return (test::HeapAllocations() - before) / 10.0;
}

}  // namespace

TEST_CASE("heap allocations per warm frame on MoBL-ARMS: IK, ID, lengths and moment arms, SO") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const int nq = model.num_coordinates();
  std::vector<msk::IkMarkerTask> tasks;
  for (int k = 0; k < static_cast<int>(model.markers.size()); ++k) tasks.push_back({k, 1.0});
  msk::MarkerIk ik(model, tasks);
  msk::KinematicsWorkspace kin(model);
  std::vector<Eigen::VectorXd> poses;
  std::vector<Eigen::Matrix3Xd> targets;
  for (int k = 0; k <= 10; ++k) {
    poses.push_back(Pose(model, 0.05 * k));
    targets.emplace_back(3, model.markers.size());
    msk::CalcBodyPoses(model, kin, poses.back());
    msk::CalcMarkerPositions(model, kin, targets.back());
  }
  Eigen::VectorXd q_ik = poses[0];
  const double ik_allocs = AllocationsPerWarmFrame([&](int k) { ik.Solve(targets[k], q_ik); });
  CHECK((q_ik - poses[10]).cwiseAbs().maxCoeff() < 1e-4);  // IK recovered the last pose (to its tolerances)

  msk::InverseDynamics id(model);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(nq, 0.2), a = Eigen::VectorXd::Constant(nq, -0.5);
  std::vector<msk::AppliedLoad> loads(1);
  loads[0].body = model.GetBody("hand");
  loads[0].force = Eigen::Vector3d(0, -20, 0);
  Eigen::VectorXd tau(nq);
  const double id_allocs = AllocationsPerWarmFrame([&](int k) { id.Calc(poses[k], u, a, loads, tau); });

  std::vector<const msk::PathDescription*> paths;
  for (const auto& m : model.muscles) paths.push_back(&m.path);
  const std::vector<int> coords = model.IndependentCoordinates();
  msk::PathWorkspace ws(model);
  Eigen::VectorXd L(paths.size());
  Eigen::MatrixXd R(paths.size(), coords.size());
  const double ma_allocs = AllocationsPerWarmFrame([&](int k) { msk::CalcLengthsAndMomentArms(model, paths, poses[k], coords, ws, L, R); });

  // The dense path (exponent 2), as in bench_motion: the thorax is free, so reserves hold it.
  msk::StaticOptimizationOptions o;
  o.force_model = msk::SoForceModel::kIdeal;
  for (const char* c : {"r_x", "r_y", "r_z", "t_x", "t_y", "t_z"}) o.reserves.push_back({model.GetCoordinate(c), 100.0});
  msk::StaticOptimizer so(model, o);
  msk::SoFrameResult r;
  const Eigen::VectorXd none;
  std::vector<Eigen::VectorXd> taus;
  for (int k = 0; k <= 10; ++k) {
    id.Calc(poses[k], u, a, loads, tau);
    taus.push_back(tau);
  }
  int dense = 0;
  const double so_allocs = AllocationsPerWarmFrame([&](int k) {
    so.Solve(poses[k], u, taus[k], none, r);
    dense += r.converged && std::string(r.solver) == "dense";
  });
  CHECK(dense == 11);
  // The streaming pipeline: all four stages and its derivative window, with a muscle held, on
  // 15 frames of one smooth reach (the window fills on the first 4).
  msk::FramePipelineOptions po;
  po.so = o;
  msk::FramePipeline pipeline(model, tasks, po);
  std::vector<Eigen::Matrix3Xd> stream;
  for (int k = 0; k < 15; ++k) {
    stream.emplace_back(3, model.markers.size());
    msk::CalcBodyPoses(model, kin, Pose(model, 0.01 * k));
    msk::CalcMarkerPositions(model, kin, stream.back());
  }
  pipeline.Reset(Pose(model, 0));
  Eigen::VectorXd held = Eigen::VectorXd::Constant(pipeline.static_optimizer().num_actuators(), std::nan(""));
  held[0] = 0.2;
  for (int k = 0; k < 4; ++k) pipeline.Step(0.01 * k, stream[static_cast<size_t>(k)], loads, held);
  int dense_ready = 0;
  const double pipeline_allocs = AllocationsPerWarmFrame([&](int k) {
    const msk::FrameOutput& out = pipeline.Step(0.01 * (4 + k), stream[static_cast<size_t>(4 + k)], loads, held);
    dense_ready += out.ready && out.so.converged && std::string(out.so.solver) == "dense";
  });
  CHECK(dense_ready == 11);
  WARN("frame pipeline: " << pipeline_allocs << " allocations per warm frame");
  CHECK(pipeline_allocs == 0);
  WARN("allocations per warm frame: IK " << ik_allocs << ", ID " << id_allocs << ", lengths + moment arms " << ma_allocs << ", SO " << so_allocs
                                         << " (" << r.solver << ")");
  CHECK(ik_allocs == 0);
  CHECK(id_allocs == 0);
  CHECK(ma_allocs == 0);
  CHECK(so_allocs == 0);
}
