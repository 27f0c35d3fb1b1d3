#pragma once
/// @file
/// The §4.8 application, evaluated (docs/intent_evaluation.md, "The block task"): one pHRIP
/// model of all four configurations' demonstrations (each learned on its own time scale); each
/// test trial is released after 0.5–1.0 s, its configuration's first demonstration is the phase
/// reference and (by default) supplies the goal, pHRIP (force only) infers the rest, and the
/// robot carries it out over the movement's length as the observation implies, N̂ = v / ρ (v
/// samples observed, ρ the open-end DTW phase). Two rules for τ, the DMP's time scale, side by
/// side on the same trials, the same model and the same horizon:
/// - kReferenceLength (thesis eq 4.13): τ = LaiTau(γ), γ the reference trajectory's length;
/// - kObservedPhase (ours): τ = LaiTau(N̂), the phase then ending where every demonstration's did.
/// A trial succeeds when the executed path ends in its configuration's end zone without
/// touching a block. With a robot the continuation is tracked by the robot's own controller
/// (damped least squares on the endpoint position with the orientation held, at 100 Hz,
/// joint speeds and positions within the URDF's limits), and the executed path is what counts.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "phri/mp/block_task.hpp"
#include "phri/mp/phrip.hpp"
#include "phri/robot/robot_model.hpp"

namespace phri {

enum class TauRule { kReferenceLength, kObservedPhase };
const char* to_string(TauRule rule);

struct BlockTaskOptions {
  HandlePhysics physics;
  int train_per_configuration = 10;  ///< thesis: 10 demonstrations per configuration
  int test_per_configuration = 3;    ///< thesis: 12 test trials
  std::uint64_t seed = 1;
  double release_min = 0.5, release_max = 1.0;  ///< s after the movement's start
  /// The test trials' pace: each lasts (0.8 s + L / 0.3 m/s)·U(1 − s, 1 + s) (the demonstrations
  /// keep 0.1). A person rarely keeps the pace of the one reference trial.
  double test_pace_spread = 0.1;
  double force_variance = 1;                    ///< σ² of the forces, N²
  bool reference_goal = true;                   ///< the reference trial supplies the goal (the thesis' protocol); false: inferred
  PhripOptions phrip;                           ///< defaults: the thesis' §4.8 DMP (30 basis functions, K 80, α 0.8)
  /// The hand-over: with a robot, the executed path is the robot's endpoint tracking the
  /// continuation from where the person's reach left it at the release.
  const RobotModel* robot = nullptr;
  Eigen::VectorXd robot_home;
};

struct BlockTrialResult {
  int trial = 0, configuration = 0;
  TauRule rule = TauRule::kReferenceLength;
  double release = 0;         ///< s
  int observed = 0;           ///< samples observed
  double phase = 0;           ///< ρ at the release
  int samples = 0;            ///< N̂, the rollout's length (both rules)
  double tau = 0;
  Eigen::MatrixXd path;       ///< the generated trajectory (plane, m, about the start)
  Eigen::MatrixXd executed;   ///< the robot's endpoint path after the release (with a robot), else = path's continuation
  Eigen::Vector2d end{0, 0};  ///< where the executed path ends
  bool in_zone = false, collision = false, success = false;
  double rmse = 0, dtw = 0;   ///< continuation against the truth (m; 50 resampled points, and DTW distance)
  double tracking_error = 0;  ///< m, worst robot endpoint error against the continuation (robot only)
  bool at_limit = false;      ///< a joint position or speed limit bound the robot (robot only)
};

struct BlockTaskEvaluation {
  std::vector<BlockConfiguration> configurations;
  std::vector<BlockTrialResult> trials;  ///< per test trial, each rule
  std::vector<int> reference_lengths;    ///< γ per configuration: its phase reference's length
  std::vector<int> demonstration_lengths;
};

/// Deterministic for a seed. Throws std::invalid_argument for a robot home of the wrong size.
BlockTaskEvaluation EvaluateBlockTask(const BlockTaskOptions& options);

/// The robot's endpoint tracking a planar path (m, about the endpoint at `q0`, orientation
/// held) at `rate`: one damped-least-squares step per tick on the position and orientation
/// error, joint speeds and positions clamped to the URDF's limits. Returns the executed planar
/// path (a row per tick), the worst tracking error and whether a limit bound.
struct TrackedPath {
  Eigen::MatrixXd path;
  double worst_error = 0;
  bool at_limit = false;
  Eigen::VectorXd q;  ///< the last joint state
};
TrackedPath TrackPlanarPath(const RobotModel& robot, const Eigen::VectorXd& q0, const Eigen::Vector3d& origin, const Eigen::Matrix3d& orientation,
                            const Eigen::Ref<const Eigen::MatrixXd>& path, double rate);

}  // namespace phri
