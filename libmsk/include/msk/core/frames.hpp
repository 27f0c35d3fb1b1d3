#pragma once
/// @file
/// Frame letters of libmsk's monogram notation (docs/style.md §3): `X_GB` is the pose of
/// frame B measured from and expressed in G; `p_BQ` is point Q measured from B's origin,
/// expressed in B.
///   G  ground
///   B  a body (its own reference frame)
///   P  a joint's parent body
///   F  a joint's frame fixed on the parent body (OpenSim's parent offset frame)
///   M  a joint's frame fixed on the child body (OpenSim's child offset frame)
///   Q  a point (marker, path point)
/// Quantities are SI and angles radians everywhere outside io/.

#include <Eigen/Geometry>

namespace msk {
using Transform = Eigen::Isometry3d;
}  // namespace msk
