#include "phri/mp/block_task_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "phri/mp/intent_evaluation.hpp"
#include "phri/robot/kinematics.hpp"

namespace phri {

const char* to_string(TauRule r) { return r == TauRule::kReferenceLength ? "eq4.13_reference_length" : "observed_phase"; }

BlockTaskEvaluation EvaluateBlockTask(const BlockTaskOptions& o) {
  BlockTaskEvaluation out;
  out.configurations = BlockConfigurations();
  const int nc = static_cast<int>(out.configurations.size());
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> N01(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<IntentTrial> train, test;
  for (int c = 0; c < nc; ++c)
    for (int k = 0; k < o.train_per_configuration; ++k) train.push_back(GenerateBlockTrial(out.configurations, c, o.physics, rng, N01));
  for (int k = 0; k < o.test_per_configuration; ++k)
    for (int c = 0; c < nc; ++c) test.push_back(GenerateBlockTrial(out.configurations, c, o.physics, rng, N01, o.test_pace_spread));
  std::vector<double> release(test.size());
  for (double& r : release) r = o.release_min + (o.release_max - o.release_min) * U(rng);
  std::vector<PhripDemonstration> demos;
  for (const IntentTrial& t : train) {
    demos.push_back({t.positions, t.forces});
    out.demonstration_lengths.push_back(static_cast<int>(t.positions.rows()));
  }
  // The phase reference of a trial: the first demonstration of its configuration (the thesis'
  // protocol for known setups, §4.8: a mean over four differently shaped paths aligns nothing).
  std::vector<int> reference_of(static_cast<size_t>(nc), -1);
  for (size_t j = 0; j < train.size(); ++j)
    if (reference_of[static_cast<size_t>(train[j].label)] < 0) reference_of[static_cast<size_t>(train[j].label)] = static_cast<int>(j);
  PhripOptions options = o.phrip;
  options.dmp.rate = o.physics.rate;
  const Phrip model(demos, options);
  for (int c = 0; c < nc; ++c)
    out.reference_lengths.push_back(static_cast<int>(train[static_cast<size_t>(reference_of[static_cast<size_t>(c)])].positions.rows()));

  Eigen::Vector3d origin(0, 0, 0);
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();
  if (o.robot) {
    if (o.robot_home.size() != o.robot->num_joints())
      throw std::invalid_argument("block task: the robot home needs " + std::to_string(o.robot->num_joints()) + " joint angles");
    RobotWorkspace ws(*o.robot);
    CalcRobotKinematics(*o.robot, ws, o.robot_home);
    origin = ws.X_WE.translation();
    R0 = ws.X_WE.linear();
  }
  for (size_t i = 0; i < test.size(); ++i) {
    const IntentTrial& t = test[i];
    const BlockConfiguration& c = out.configurations[static_cast<size_t>(t.label)];
    const int N = static_cast<int>(t.positions.rows());
    const int v = std::clamp(static_cast<int>(std::lround(release[i] * o.physics.rate)), 3, N - 2);
    const Eigen::MatrixXd pos = t.positions.topRows(v), frc = t.forces.topRows(v);
    Eigen::VectorXd q_release;
    if (o.robot) q_release = RobotJointPath(*o.robot, o.robot_home, t.truth.topRows(v)).bottomRows(1).transpose();
    const Eigen::MatrixXd& reference = train[static_cast<size_t>(reference_of[static_cast<size_t>(t.label)])].positions;
    // The thesis' protocol for known setups: the reference trial supplies the goal too. The
    // inference is the rules' common part; they differ only in the τ of the rollout.
    const Eigen::VectorXd goal = reference.bottomRows(1).transpose();
    const PhripInference inf = model.Infer(pos, frc, reference, PhripObservation::kForceOnly, o.force_variance, -1, o.reference_goal ? &goal : nullptr);
    for (const TauRule rule : {TauRule::kReferenceLength, TauRule::kObservedPhase}) {
      BlockTrialResult r;
      r.trial = static_cast<int>(i);
      r.configuration = t.label;
      r.rule = rule;
      r.release = release[i];
      r.observed = v;
      r.phase = inf.phase;
      // Both rules run the same horizon from the release: the observation at its own pace, the
      // movement's whole length N̂ = v / ρ (the person took v samples to reach the phase ρ).
      // They differ in τ only: eq 4.13 takes it from the reference trajectory's length γ, ours
      // from N̂. With τ(γ) for a movement of N̂ samples the phase ends at (1 − ατ(γ)Δt)^N̂ instead
      // of the ~0.44 every demonstration was learned to (LaiTau keeps that end fixed): past the
      // last basis function when N̂ > γ, so the forcing term dies and the end is pulled to
      // g − x(g − y0), short of the goal; short of it when N̂ < γ, so the shape is not finished.
      r.samples = std::max(v + 2, static_cast<int>(std::lround(v / std::max(inf.phase, 1e-3))));
      r.tau = rule == TauRule::kReferenceLength ? LaiTau(static_cast<int>(reference.rows())) : LaiTau(r.samples);
      const int from = v;
      r.path = model.ContinueOver(inf.theta, pos, from, r.samples, r.tau);
      const Eigen::MatrixXd continuation = r.path.bottomRows(r.path.rows() - from);
      if (o.robot) {
        const TrackedPath tracked = TrackPlanarPath(*o.robot, q_release, origin, R0, continuation, o.physics.rate);
        r.executed = tracked.path;
        r.tracking_error = tracked.worst_error;
        r.at_limit = tracked.at_limit;
      } else {
        r.executed = continuation;
      }
      r.end = r.executed.bottomRows(1).transpose();
      r.in_zone = (r.end - c.zone).norm() <= c.zone_radius;
      r.collision = TouchesBlock(c, r.executed);
      r.success = r.in_zone && !r.collision;
      const IntentScore s = ScoreContinuation(IntentTask::kTwoTargets, t, r.path, from, v);
      r.rmse = s.rmse;
      r.dtw = s.dtw;
      out.trials.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace phri
