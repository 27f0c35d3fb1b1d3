#pragma once
// OpenSim's ellipsoid "fan" (path/ellipsoid_fan.cpp): the sum of the unit vectors from 298
// points of the chord a segment cuts through the ellipsoid to their "nearest" surface points,
// whose direction picks the wrapping plane's third point (path/opensim_ellipsoid_wrap.cpp) — and
// its first-order form about a chord, which a moment arm's steps use instead of 298 Newton
// iterations each (EllipsoidFan, msk/path/wrap_surface.hpp).

#include <Eigen/Core>

#include "msk/path/wrap_surface.hpp"

namespace msk::internal {

// The fan over the chord from r1 along `chord` (OpenSim's normalized coordinates, semi-axes
// `semi`): its sum, and with `rate` its derivatives by r1 and the chord (`valid` set where they hold).
EllipsoidFan OpenSimFan(const Eigen::Vector3d& semi, const Eigen::Vector3d& r1, const Eigen::Vector3d& chord, bool rate);

// The sum to first order at a nearby chord: fan.sum + fan.jacobian · (r1 − fan.x1, chord − fan.chord).
Eigen::Vector3d FanNear(const EllipsoidFan& fan, const Eigen::Vector3d& r1, const Eigen::Vector3d& chord);

}  // namespace msk::internal
