#pragma once
/// @file
/// Forward kinematics, the geometric Jacobian, its damped least-squares inverse (thesis eq 3.2)
/// and recursive Newton–Euler inverse dynamics of a RobotModel. None of these allocate.
///
/// References
/// - [Featherstone 2008] R. Featherstone, "Rigid Body Dynamics Algorithms", Springer 2008,
///   §5.3 (the recursive Newton–Euler algorithm, Table 5.1).
/// - [Wampler 1986] C. W. Wampler, "Manipulator inverse kinematic solutions based on vector
///   formulations and damped least-squares methods", IEEE Trans. SMC 16(1), 1986.

#include <Eigen/Core>

#include "phri/robot/robot_model.hpp"

namespace phri {

/// Body poses ws.X_WB and the endpoint pose ws.X_WE at joint positions q (size n).
void CalcRobotKinematics(const RobotModel& model, RobotWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Geometric Jacobian of the endpoint origin, world-aligned, after CalcRobotKinematics:
/// J (6 x n), rows 0–2 the linear velocity of E's origin, rows 3–5 the angular velocity, in W.
void CalcEndpointJacobian(const RobotModel& model, const RobotWorkspace& ws, Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

/// Damped least squares (thesis eq 3.2): q̇ = Jᵀ (J Jᵀ + λ² I₆)⁻¹ ẋ for a 6 x n Jacobian and the
/// desired endpoint twist ẋ (linear first, then angular, in W). λ = 0.1 by default.
void CalcDampedLeastSquares(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J, const Vector6d& xdot,
                            double lambda, Eigen::Ref<Eigen::VectorXd> qdot);

/// Joint torques τ = M(q) q̈ + C(q, q̇) q̇ + g(q) by [Featherstone 2008] RNEA, gravity from the
/// model; returns ws.tau (size n).
const Eigen::VectorXd& CalcInverseDynamics(const RobotModel& model, RobotWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a);

}  // namespace phri
