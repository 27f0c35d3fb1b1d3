#pragma once
// What both cylinder wraps (the geodesic one and OpenSim's placement) decide the same way,
// in the cylinder's frame (axis z): whether a straight segment p1p2 wraps at all.

#include <Eigen/Core>

#include "msk/path/wrap_surface.hpp"

namespace msk::internal {

/// OpenSim's DSIGN: zero counts as positive.
inline double SignOf(double x) { return x >= 0 ? 1.0 : -1.0; }

/// kInside when an end point lies within the radius; unconstrained, kMandatory when the segment
/// cuts the cylinder (its closest approach to the axis is inside the radius, between the ends),
/// else kNoWrap; constrained to the side `sign` of `axis`, kMandatory when it cuts, kWrapped
/// when one end is on the allowed side and the segment passes the forbidden one, kNoWrap when
/// it stays on the allowed side, and kWrapped when both ends are on the forbidden side (the path
/// must go round the allowed one).
inline WrapStatus CylinderContact(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double R, bool constrained, int axis, int sign) {
  if (p1.head<2>().norm() < R || p2.head<2>().norm() < R) return WrapStatus::kInside;
  const Eigen::Vector3d d = p2 - p1;
  const double dd = d.head<2>().squaredNorm();
  const double t = dd > 0 ? -p1.head<2>().dot(d.head<2>()) / dd : 0.0;
  const Eigen::Vector3d near = p1 + t * d;
  const bool cuts = near.head<2>().norm() < R && t > 0 && t < 1;
  if (!constrained) return cuts ? WrapStatus::kMandatory : WrapStatus::kNoWrap;
  if (SignOf(p1[axis]) != sign && SignOf(p2[axis]) != sign) return WrapStatus::kWrapped;
  if (cuts) return WrapStatus::kMandatory;
  if (SignOf(p1[axis]) != SignOf(p2[axis]) && SignOf(near[axis]) != sign) return WrapStatus::kWrapped;
  return WrapStatus::kNoWrap;
}

}  // namespace msk::internal
