#pragma once
/// @file
/// Admittance control of the robot endpoint (thesis eq 3.1–3.2): the endpoint wrench sets the
/// desired endpoint twist, ẋ = K_a F_EE, and damped least squares turns it into joint speeds,
/// q̇ = J*(q) ẋ with J* = Jᵀ(JJᵀ + λ²I)⁻¹, so speeds stay bounded near singularities
/// (|q̇| ≤ |ẋ| / 2λ). The command then respects the joint velocity limits (scaled as a whole, so
/// the direction of motion is kept) and the position limits over the next step.

#include <Eigen/Core>

#include "phri/robot/robot_model.hpp"

namespace phri {

struct AdmittanceParameters {
  /// K_a: maps (f, τ) in W to (v, ω) in W. Default: 0.025 m/(N·s) on forces (the thesis' pilot
  /// range is 0.020–0.030), zero on torques (the endpoint keeps its orientation).
  Matrix6d gain = (Vector6d() << 0.025, 0.025, 0.025, 0, 0, 0).finished().asDiagonal();
  double lambda = 0.1;            ///< DLS damping
  double dt = 0.01;               ///< s, control period (Sawyer's 100 Hz)
  double velocity_fraction = 1;   ///< fraction of each joint's URDF velocity limit allowed
};

/// What one control step did, for logging.
struct AdmittanceStep {
  bool velocity_limited = false;  ///< the command was scaled down to the velocity limits
  bool position_limited = false;  ///< some joint was stopped at a position limit
};

/// A steppable controller. Holds its scratch (Jacobian, workspace), so a step does not allocate.
class AdmittanceController {
 public:
  AdmittanceController(const RobotModel& model, const AdmittanceParameters& params);

  const AdmittanceParameters& parameters() const { return params_; }

  /// Joint speeds for the endpoint wrench `F_W` (force, torque in W) at joint positions q,
  /// and the positions one step later (q + dt q̇). Both after the limits.
  AdmittanceStep Step(const Eigen::Ref<const Eigen::VectorXd>& q, const Vector6d& F_W, Eigen::Ref<Eigen::VectorXd> qdot,
                      Eigen::Ref<Eigen::VectorXd> q_next);

  /// The desired endpoint twist of the last step (eq 3.1) and the one the robot's joints
  /// actually produce, J q̇ (they differ by the damping error and the limits).
  const Vector6d& desired_twist() const { return xdot_desired_; }
  const Vector6d& achieved_twist() const { return xdot_achieved_; }

 private:
  const RobotModel& model_;
  AdmittanceParameters params_;
  RobotWorkspace ws_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_;
  Vector6d xdot_desired_ = Vector6d::Zero(), xdot_achieved_ = Vector6d::Zero();
};

/// Runs the controller from q0 under a wrench profile sampled every dt: wrenches is
/// num_steps x 6 (force, torque in W). Returns (num_steps + 1) x n joint positions, the first
/// row q0. `steps`, if given, receives what each step did.
Eigen::MatrixXd SimulateAdmittance(const RobotModel& model, const AdmittanceParameters& params,
                                   const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::MatrixXd>& wrenches,
                                   std::vector<AdmittanceStep>* steps = nullptr);

}  // namespace phri
