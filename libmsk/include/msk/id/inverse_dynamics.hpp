#pragma once
/// @file
/// Inverse dynamics (docs/requirements.md §5): the generalized forces that, with gravity, the external loads
/// and the model's passive forces, produce the given accelerations,
///   τ = M(q) q̈ + C(q, q̇) − G(q) − Jᵀ F_ext − f_passive(q, q̇),
/// for every coordinate — dependent and locked ones included, constraints ignored, as
/// OpenSim's InverseDynamicsTool reports them. Muscles are never applied.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/id/coordinate_limit_force.hpp"
#include "msk/id/external_loads.hpp"
#include "msk/id/newton_euler.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"

namespace msk {

struct InverseDynamicsOptions {
  bool coordinate_limit_forces = true;  ///< include the model's CoordinateLimitForces
  /// Forces left out by name (OpenSim's forces_to_exclude, less its group names).
  std::vector<std::string> excluded_forces;
  /// The exact velocity terms where one coordinate drives several rotations of a joint, instead
  /// of OpenSim 4.6's (NewtonEulerOptions; docs/inverse_dynamics.md).
  bool exact_coupled_rotations = false;
};

/// The model's CoordinateLimitForces that `options` applies.
std::vector<CoordinateLimitForce> AppliedLimitForces(const Model& model, const InverseDynamicsOptions& options);

/// The model's forces that the dynamics here do not apply, one line per force type for a
/// one-time note on stderr: Ligament, PathSpring, PointToPointSpring, BushingForce (their
/// forces are not computed yet) and, unless `muscles_excluded`, the muscles (OpenSim's ID
/// applies them at their default state when forces_to_exclude does not list Muscles). Forces
/// named in `excluded` are not listed. Empty when everything the model has is applied.
std::vector<std::string> ForcesNotApplied(const Model& model, const std::vector<std::string>& excluded, bool muscles_excluded);

/// Inverse dynamics of a model along a motion: the Newton–Euler algorithm (id/newton_euler.hpp)
/// with the model's limit forces, no allocation per call. One per thread.
class InverseDynamics {
 public:
  InverseDynamics(const Model& model, InverseDynamicsOptions options = {});

  /// τ (size nq, model coordinate order) at coordinates q, speeds u and accelerations udot
  /// (size nq each), with `loads` in ground (see ExternalLoadSet::At).
  void Calc(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
            const Eigen::Ref<const Eigen::VectorXd>& udot, const std::vector<AppliedLoad>& loads, Eigen::Ref<Eigen::VectorXd> tau);

  /// Body poses of the last Calc (for expressing loads in body frames).
  const KinematicsWorkspace& kinematics() const { return ws_.kinematics; }
  /// Updates kinematics() to q without dynamics (to place loads before Calc).
  void UpdateKinematics(const Eigen::Ref<const Eigen::VectorXd>& q);

  const std::vector<CoordinateLimitForce>& coordinate_limit_forces() const { return limits_; }

 private:
  const Model& model_;
  NewtonEulerWorkspace ws_;
  NewtonEulerOptions newton_euler_;
  std::vector<CoordinateLimitForce> limits_;
};

/// "<coordinate>_moment" for rotational coordinates, "<coordinate>_force" otherwise (OpenSim's
/// labels; coupled coordinates are not rotational to OpenSim).
std::string GeneralizedForceLabel(const Model& model, int coordinate);

}  // namespace msk
