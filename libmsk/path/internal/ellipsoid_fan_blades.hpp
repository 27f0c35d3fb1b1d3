#pragma once
// The blades of OpenSim's ellipsoid fan (path/ellipsoid_fan.cpp): for each chord point y whose
// "nearest" surface point x a GemsSextic found, the unit vector v = (x − y)/|x − y| and, for the
// fan's first-order form, its derivative K = ∂v/∂y. 298 per fan, each some twenty divisions,
// so they run four at a time on SIMD lanes (path/internal/simd_lanes.hpp), every operation the
// scalar blade's in its order (FanBladeAlone; tests/msk/path/ellipsoid_fan_blades_test.cpp).

#include <Eigen/Core>

#include "path/internal/ellipsoid_nearest_lanes.hpp"

namespace msk::internal {

struct FanBlade {
  Eigen::Vector3d v;  // unit vector from y to x (x − y as it is where that is zero)
  Eigen::Matrix3d K;  // ∂v/∂y, only where has_rate
  bool has_rate;      // false without `rate`, and where x − y is zero, the iteration stopped off the surface or S vanishes
};

/// One blade from a solved state (the scalar reference); K only with `rate`.
FanBlade FanBladeAlone(const GemsSextic& state, const Eigen::Vector3d& y, bool rate);

/// FanBladeAlone for n solved states of one ellipsoid at their points y, into out[0 … n−1].
void CalcFanBlades(const GemsSextic* states, const Eigen::Vector3d* y, int n, bool rate, FanBlade* out,
                   LaneInstructions instructions = LaneInstructions::kBest);

}  // namespace msk::internal
