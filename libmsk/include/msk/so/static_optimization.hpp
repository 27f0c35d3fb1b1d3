#pragma once
/// @file
/// Static optimisation (docs/requirements.md §6, thesis eq 5.5): per frame, the activations a of the muscles
/// (and of optional reserve actuators) that minimise Σ a_i^p while the actuators' generalized
/// forces balance inverse dynamics on the independent coordinates,
///   Σ_i r_ij (a_i F_i^active + F_i^passive) = τ_j,   τ = Jᵀ τ_ID   (couplers projected out),
/// with r = −dL/dq the moment arms (path/moment_arm.hpp) and a_i inside its bounds.
///
/// Two objectives:
/// - kTorque, the thesis' formulation: the force model is a choice (ideal F0, or the
///   force-length-velocity bound with the relaxed muscle's passive force added, the tendon's
///   compliance kept: MuscleForceLaw::ForceLengthVelocityElastic), bounds are the muscles'
///   control range (default [0, 1]), and coordinates whose |τ_j| is below `skip_below` are left
///   unconstrained.
/// - kOpenSim, what OpenSim's StaticOptimization computes: the optimal force is the rigid-tendon
///   active fibre force at full activation (use_muscle_physiology) or F0, without passive force,
///   the moment arms are the ones OpenSim applies (path/opensim_moment_arm.hpp: −dL/dq less
///   the moving-point terms it drops), every independent coordinate is matched (OpenSim matches accelerations there; with the
///   couplers enforced that is the same linear system premultiplied by the reduced mass matrix,
///   so it has the same solutions), and the lower bound is 0.01 as OpenSim 4.6 uses for its
///   muscles.
/// The model's own actuators that apply force (CoordinateActuator, PointActuator,
/// TorqueActuator: OpenSim's reserves and residuals) take part as OpenSim's StaticOptimization
/// has them: control in [min_control, max_control], force control · optimal_force, and its
/// control in the objective Σ |a|^p like a muscle's activation. Activations given as fixed
/// (the grip-strength override) are held; their forces move to the right-hand side before the
/// rest are optimised.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "msk/model/model.hpp"
#include "msk/muscle/force_law.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/so/actuator_generalized_force.hpp"
#include "msk/so/bounded_least_norm.hpp"
#include "msk/so/interior_point.hpp"

namespace msk {

enum class SoObjective { kTorque, kOpenSim };
enum class SoForceModel { kIdeal, kForceLengthVelocity };

/// A coordinate actuator added to the muscles (OpenSim's reserve actuators): generalized force
/// a·optimal_force on one independent coordinate, a in [lower, upper].
struct ReserveActuator {
  int coordinate = -1;
  double optimal_force = 1;
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
};

struct StaticOptimizationOptions {
  SoObjective objective = SoObjective::kTorque;
  SoForceModel force_model = SoForceModel::kIdeal;
  double exponent = 2;
  double skip_below = 0.1;  ///< N·m (or N), torque objective only
  std::vector<ReserveActuator> reserves;
  double constraint_tolerance = 1e-8;  ///< N·m, largest accepted |Σ r F − τ|
  /// Exponent 2: the dual Newton solver (so/bounded_least_norm.hpp); Ipopt only where it fails
  /// without a proof that no bounded activations balance the torques. A proven frame is
  /// reported failed with the bounded least-squares compromise, without Ipopt.
  bool dense_fast_path = true;
  /// OpenSim objective: balance with the moment arms OpenSim applies (true) or with −dL/dq (false).
  bool opensim_moment_arms = true;
  InteriorPointOptions ipopt;
};

struct SoFrameResult {
  Eigen::VectorXd activation;  ///< per actuator (muscles, the model's actuators, then reserves)
  Eigen::VectorXd force;       ///< N for muscles (along the path), N·m or N for reserves
  bool converged = false;
  int iterations = 0;
  double residual = 0;        ///< max |Σ r F − τ| over the matched coordinates
  double reserve_torque = 0;  ///< largest |force| of a non-muscle actuator (model actuators and reserves), N or N·m
  int constrained = 0;        ///< coordinates matched this frame
  const char* solver = "";    ///< "dense", "ipopt", or "none" (no free actuator)
  std::string message;        ///< why a frame failed
};

/// A static-optimisation problem, fixed once built: the model, the options, the actuators taking
/// part (muscles, the model's actuators, reserves), their force laws, paths and bounds. Nothing
/// in it changes while solving, so threads share one, each with its own SoWorkspace. The model
/// must outlive it.
class SoProblem {
 public:
  /// Uses every muscle and actuator that applies force. Throws std::invalid_argument for
  /// reserves on coordinates that are not independent, and for actuators it cannot apply.
  SoProblem(const Model& model, StaticOptimizationOptions options);

  const Model& model() const { return *model_; }
  const StaticOptimizationOptions& options() const { return options_; }
  const std::vector<std::string>& actuator_names() const { return names_; }
  int num_muscles() const { return static_cast<int>(muscles_.size()); }
  int num_actuators() const { return static_cast<int>(names_.size()); }
  /// Model indices of the muscles, in actuator order.
  const std::vector<int>& muscles() const { return muscles_; }
  /// Model indices of the model's actuators, in actuator order after the muscles.
  const std::vector<int>& model_actuators() const { return actuators_; }
  /// The independent coordinates whose torques are balanced.
  const std::vector<int>& coordinates() const { return independent_; }
  const std::vector<MuscleForceLaw>& force_laws() const { return laws_; }
  const std::vector<const PathDescription*>& paths() const { return paths_; }
  /// Activation bounds per actuator.
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  const Model* model_;
  StaticOptimizationOptions options_;
  std::vector<int> muscles_, independent_, actuators_;
  std::vector<std::string> names_;
  std::vector<MuscleForceLaw> laws_;
  std::vector<const PathDescription*> paths_;
  Eigen::VectorXd lower_, upper_;
};

/// Everything a solve of one SoProblem writes, sized once for it (a warm frame of the same shape
/// allocates nothing on the dense path), and the warm start: the last solution and multiplier.
/// One per thread.
struct SoWorkspace {
  explicit SoWorkspace(const SoProblem& problem);
  const SoProblem* problem;  ///< the problem it was sized for (SolveSo refuses others)
  ActuatorForceWorkspace actuators;
  /// Moment arms come from the path OpenSim applies tension on (ForcePathConvention), MTU
  /// lengths from the model's own convention (what it reports).
  PathWorkspace paths, lengths;
  Eigen::VectorXd actuator_column;
  /// The last frame's linear system in every independent coordinate: J the coupler Jacobian,
  /// R the moment arms (muscles x coordinates), L the MTU lengths, G the generalized force per
  /// unit activation, g0 the passive generalized force, tau the projected inverse dynamics.
  Eigen::MatrixXd J, R, G, speed_arms;
  Eigen::VectorXd L, speed, g0, tau, active, passive;
  /// L holds the force path's lengths, not yet the reported ones: the ideal force model needs
  /// no lengths, so SolveSo leaves that second evaluation of every path to CalcReportedLengths.
  bool lengths_pending = false;
  /// The warm start: the last converged activations, the multiplier and the rows it belongs to.
  Eigen::VectorXd last, lambda;
  std::vector<int> last_rows;
  bool last_infeasible = false;  ///< the last frame was proven infeasible: the next tries the proof first
  Eigen::VectorXd carried;       ///< its compromise's multiplier carried to this frame's rows
  // Per-frame scratch: the independent speeds, the rows matched and columns free this frame,
  // their subsystem A x = b with bounds and start, every actuator's activation, and G a.
  Eigen::VectorXd u_ind, b, lo, hi, x, fit, a_all, rhs, Ga, err;
  Eigen::MatrixXd A;
  std::vector<int> rows, cols;
  LeastNormWorkspace dense;
  std::unique_ptr<InteriorPointSolver> ipopt;  ///< made at the first frame the dense path cannot settle
};

/// One frame: q, u (size nq, dependent coordinates consistent) and inverse dynamics τ_ID (size
/// nq). `fixed` (size num_actuators, or empty): a value holds that actuator's activation, NaN
/// leaves it free. The workspace's last solution is the warm start. Throws
/// std::invalid_argument for a workspace made for another problem.
void SolveSo(const SoProblem& problem, SoWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
             const Eigen::Ref<const Eigen::VectorXd>& tau_id, const Eigen::VectorXd& fixed, SoFrameResult& out);

/// The MTU lengths (the model's reported convention) at the last SolveSo's pose, in ws.L:
/// computed there with force–length–velocity, here on first asking with the ideal force model.
const Eigen::VectorXd& CalcReportedLengths(const SoProblem& problem, SoWorkspace& ws);

/// A problem with its workspace, for code that solves on one thread (the tools, the pipeline).
class StaticOptimizer {
 public:
  /// See SoProblem.
  StaticOptimizer(const Model& model, StaticOptimizationOptions options) : problem_(model, std::move(options)), ws_(problem_) {}
  StaticOptimizer(const StaticOptimizer&) = delete;  // the workspace is the problem's
  StaticOptimizer& operator=(const StaticOptimizer&) = delete;

  const std::vector<std::string>& actuator_names() const { return problem_.actuator_names(); }
  int num_muscles() const { return problem_.num_muscles(); }
  int num_actuators() const { return problem_.num_actuators(); }
  /// Model indices of the muscles, in actuator order.
  const std::vector<int>& muscles() const { return problem_.muscles(); }
  const std::vector<int>& coordinates() const { return problem_.coordinates(); }

  /// See SolveSo.
  void Solve(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
             const Eigen::Ref<const Eigen::VectorXd>& tau_id, const Eigen::VectorXd& fixed, SoFrameResult& out) {
    SolveSo(problem_, ws_, q, u, tau_id, fixed, out);
  }

  /// The linear system of the last Solve, in every independent coordinate: generalized force per
  /// unit activation (coordinates x actuators), generalized force at zero activation (passive),
  /// and the projected inverse dynamics τ (for checks and reports).
  const Eigen::MatrixXd& generalized_force_per_activation() const { return ws_.G; }
  const Eigen::VectorXd& passive_generalized_force() const { return ws_.g0; }
  const Eigen::VectorXd& projected_torque() const { return ws_.tau; }
  /// Moment arms (muscles x independent coordinates) and MTU lengths of the last Solve (the
  /// lengths evaluated on first asking with the ideal force model, CalcReportedLengths).
  const Eigen::MatrixXd& moment_arms() const { return ws_.R; }
  const Eigen::VectorXd& lengths() { return CalcReportedLengths(problem_, ws_); }
  const SoProblem& problem() const { return problem_; }

 private:
  SoProblem problem_;
  SoWorkspace ws_;
};

}  // namespace msk
