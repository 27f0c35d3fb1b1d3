#pragma once
/// @file
/// Where a path point is at a pose, from its description alone: moving points follow their
/// functions, conditional points are part of the path inside their coordinate range.

#include <Eigen/Core>

#include "msk/model/muscle_description.hpp"

namespace msk {

/// Location of a path point in its body at q (moving points follow their functions).
Eigen::Vector3d PathPointLocation(const PathPoint& point, const Eigen::Ref<const Eigen::VectorXd>& q);
/// Whether a path point is part of the path at q (conditional points inside their range).
bool PathPointActive(const PathPoint& point, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace msk
