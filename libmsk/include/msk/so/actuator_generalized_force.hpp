#pragma once
/// @file
/// What one unit of an actuator's force does to the independent coordinates: the column it
/// adds to static optimisation's balance Σ_i G_ji a_i = τ_j (static_optimization.hpp), by
/// virtual work (u = q̇ for OpenSim's function-based joints):
/// - CoordinateActuator: its coordinate's row of ∂q/∂q_ind (the couplers carry a force on a
///   dependent coordinate to the independent ones);
/// - PointActuator, force f at body point Q: (∂p_GQ/∂q_ind)ᵀ f;
/// - TorqueActuator, torque T on body A and −T on B: (∂ω_A/∂q_ind − ∂ω_B/∂q_ind)ᵀ T.
/// The body Jacobians are model/motion_jacobian.hpp's, computed once per pose for all actuators.

#include <Eigen/Core>
#include <vector>

#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"
#include "msk/model/motion_jacobian.hpp"

namespace msk {

/// Body poses and motion Jacobians at one pose, for the actuators of one model and one set of
/// independent coordinates; sized once.
struct ActuatorForceWorkspace {
  ActuatorForceWorkspace(const Model& model, std::vector<int> independent);
  KinematicsWorkspace kinematics;
  MotionJacobianWorkspace jacobians;
  Eigen::Matrix3Xd point_jacobian;
};

/// Poses and Jacobians at q (couplers consistent); call once per pose, before the columns.
void UpdateActuatorKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, ActuatorForceWorkspace& ws);

/// Generalized force on the workspace's independent coordinates per unit force of actuator `a`
/// (N or N·m, before optimal_force), at the pose of the last UpdateActuatorKinematics. Throws
/// std::invalid_argument for a PathActuator (its path tension is not wired in yet).
void CalcActuatorGeneralizedForce(const Actuator& a, ActuatorForceWorkspace& ws, Eigen::Ref<Eigen::VectorXd> g);

}  // namespace msk
