#pragma once
/// @file
/// What one unit of an actuator's force does to the independent coordinates: the column it
/// adds to static optimisation's balance Σ_i G_ji a_i = τ_j (static_optimization.hpp). For a
/// CoordinateActuator that is its coordinate's row of the coupler Jacobian; for a point force f
/// at body point Q it is ∂p_GQ/∂q_ind · f, for a torque T between bodies A and B it is
/// (∂ω_A/∂u_ind − ∂ω_B/∂u_ind) · T (the principle of virtual work; u = q̇ for OpenSim's
/// function-based joints). The body Jacobians are central differences of the forward
/// kinematics along each independent coordinate with the couplers followed.

#include <Eigen/Core>
#include <vector>

#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"

namespace msk {

/// Scratch for CalcActuatorGeneralizedForce, sized for its model.
struct ActuatorForceWorkspace {
  explicit ActuatorForceWorkspace(const Model& model);
  KinematicsWorkspace at, plus, minus;
  Eigen::VectorXd q_plus, q_minus;
  Eigen::MatrixXd coupler_jacobian;  ///< nq x n_independent
};

/// Generalized force on `independent` (model coordinate indices) per unit force of actuator
/// `a` (N or N·m, before optimal_force) at coordinates q (couplers consistent). Throws
/// std::invalid_argument for a PathActuator (its path tension is not wired in yet).
void CalcActuatorGeneralizedForce(const Model& model, const Actuator& a, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::vector<int>& independent, ActuatorForceWorkspace& ws, Eigen::Ref<Eigen::VectorXd> g);

}  // namespace msk
