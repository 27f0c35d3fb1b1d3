#pragma once
/// @file
/// Scaling a model to a participant the way OpenSim 4.6's Model::scale does (docs/scaling.md):
/// each body's scale factors (x, y, z in its own frame) applied to everything expressed in that
/// body's frame, its mass and inertia scaled, the total mass set, and the muscles' optimal fibre
/// and tendon slack lengths rescaled with their paths.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/model/model.hpp"

namespace msk {

/// OpenSim's Scale: the factors of one body (a segment name that is not a body, e.g. ground or
/// an offset frame, scales nothing, as in OpenSim, where an offset frame follows its base body).
struct BodyScale {
  std::string segment;
  Eigen::Vector3d factors{1, 1, 1};
};

struct ScaleModelOptions {
  /// Keep every body's mass (true) or multiply it by |sx·sy·sz| (false, OpenSim's default);
  /// the inertias follow the geometry either way.
  bool preserve_mass_distribution = false;
  /// > 0: afterwards every mass and inertia is multiplied by one factor so that the bodies'
  /// masses add up to this (kg); otherwise the masses stay as scaled.
  double final_mass = -1;
};

/// The scaled copy of `model` (OpenSim's Model::scale, docs/scaling.md §1):
/// - every location in a scaled body's frame is multiplied by its factors element by element: the
///   mass centre, the joint frames on it (a joint's parent frame by the parent's factors, its
///   child frame by the child's), markers, path points (a moving point's functions through a
///   MultiplierFunction), wrap surfaces' origins, a force's own offset frames (a BushingForce's);
/// - a CustomJoint's translation functions (other than the identity) by |axis|·s of the parent;
/// - wrap surfaces' sizes by the factors along their own axes (|R_k ⊙ s|): ellipsoid semi-axes
///   one each, cylinder radius by the mean of x and y and length by z, torus radii by the mean of
///   x and y, sphere radius by the mean of all three;
/// - inertia: uniform factors scale it by s² (and the mass factor), otherwise through the
///   equivalent cylinder OpenSim assumes (its smallest principal term as the axis); a body of
///   no mass gets no inertia;
/// - then the total mass (options.final_mass), and last the optimal fibre and tendon slack
///   lengths of the muscles (and a ligament's resting length) by their path's new length over
///   its old one, both at the model's default pose in OpenSim's path convention.
/// Throws std::invalid_argument for a non-finite or zero factor.
Model ScaleModel(const Model& model, const std::vector<BodyScale>& scales, const ScaleModelOptions& options = {});

/// OpenSim's cylinder rule for a body's inertia about its mass centre: the new inertia of a body
/// of `mass` (kg, before any mass scaling) under factors s, with `mass_factor` applied on top
/// (|sx·sy·sz| when the mass scales, 1 when it is preserved).
Eigen::Matrix3d ScaleInertia(const Eigen::Matrix3d& inertia, double mass, const Eigen::Vector3d& s, double mass_factor);

}  // namespace msk
