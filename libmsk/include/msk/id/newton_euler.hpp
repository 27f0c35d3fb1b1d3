#pragma once
/// @file
/// Inverse dynamics by the recursive Newton–Euler algorithm over the model's own joint
/// kinematics (docs/requirements.md §5), without Simbody and without allocating per call:
///   τ_i = Σ_{bodies b below the joint of q_i} V_{b,i}·(m_b a_b − m_b g − f_b) + Ω_{b,i}·(I_b α_b + ω_b × I_b ω_b − n_b)
///         − f_limit,i(q_i, q̇_i)
/// for every coordinate, constraints (couplers, locks) ignored, as OpenSim's
/// InverseDynamicsTool reports them (Simbody's calcResidualForceIgnoringConstraints). Each
/// joint is OpenSim's CustomJoint form: three rotations f_k(q) about body-fixed axes, then three
/// translations along F's axes; u = q̇. A forward pass carries every body's angular velocity and
/// acceleration and its origin's velocity and acceleration from ground outwards; a backward pass
/// sums each subtree's inertial-minus-applied wrench and projects it on the joint's partial
/// velocities (V, Ω: what one unit of q̇_i moves the joint's child by).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "msk/id/coordinate_limit_force.hpp"
#include "msk/id/external_loads.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"

namespace msk {

/// Per-thread buffers of CalcNewtonEulerInverseDynamics, sized once for a model.
struct NewtonEulerWorkspace {
  explicit NewtonEulerWorkspace(const Model& model);
  KinematicsWorkspace kinematics;  ///< the body poses of the last call
  // Per body, in ground: angular velocity and acceleration, the origin's velocity and
  // acceleration, and the subtree's wrench (force, moment about the ground origin).
  std::vector<Eigen::Vector3d> omega, alpha, v0, a0, force, moment;
  // Per joint: its M origin in ground, each axis' direction in ground (rotations: the axis as the
  // earlier rotations of the joint have turned it) and f_k'(q) of its function.
  std::vector<Eigen::Vector3d> origin_M;
  std::vector<std::array<Eigen::Vector3d, 6>> axis_G;
  std::vector<std::array<double, 6>> slope;
  std::vector<std::array<int, 6>> mobility;  ///< per joint axis: its coordinate's index among the joint's, or −1
};

struct NewtonEulerOptions {
  /// false (default): the velocity terms of OpenSim 4.6 (Simbody's FunctionBased mobilizer),
  /// which differ from the exact ones where one coordinate drives two or more of a joint's
  /// rotations (Rajagopal 2016's knees: a power imbalance τ·q̇ − dT/dt of 2.5e-4 W in 33 W at
  /// 2 rad/s). true: the exact ones. docs/inverse_dynamics.md.
  bool exact_coupled_rotations = false;
};

/// τ (size nq) at (q, q̇, q̈) with `loads` in ground and the given coordinate limit forces.
/// Throws std::invalid_argument for wrong sizes or a workspace made for another model.
void CalcNewtonEulerInverseDynamics(const Model& model, NewtonEulerWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& u, const Eigen::Ref<const Eigen::VectorXd>& udot,
                                    const std::vector<AppliedLoad>& loads, const std::vector<CoordinateLimitForce>& limits,
                                    Eigen::Ref<Eigen::VectorXd> tau, const NewtonEulerOptions& options = {});

}  // namespace msk
