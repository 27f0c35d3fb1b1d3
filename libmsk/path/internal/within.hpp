#pragma once
// Whether two points agree to a tolerance in every component: how a moment arm's steps recognise
// a segment end or a chord of the pose they are taken about (path/geometry_path.cpp,
// path/opensim_ellipsoid_wrap.cpp).

#include <Eigen/Core>
#include <cmath>

namespace msk::internal {

// Every component within `tolerance` (false where either has a NaN).
inline bool Within(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double tolerance) {
  return std::abs(x[0] - y[0]) <= tolerance && std::abs(x[1] - y[1]) <= tolerance && std::abs(x[2] - y[2]) <= tolerance;
}

}  // namespace msk::internal
