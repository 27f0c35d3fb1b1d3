#pragma once
/// @file
/// Reads a robot arm from URDF with urdfdom (docs/requirements.md §8).

#include <string>

#include "phri/robot/robot_model.hpp"

namespace phri {

/// The serial chain from `base_link` to `tip_link`. Fixed joints on the chain fold into the
/// next joint's placement (or the tip frame). Every link rigidly attached to a moving body —
/// through fixed joints, or through a movable joint off the chain, held at 0 (Sawyer's
/// head_pan) — has its inertia folded into that body. Links fixed to the base are ignored.
/// Throws ParseError for an unreadable or invalid file, unknown links, or a tip that is not
/// below the base.
RobotModel ReadUrdf(const std::string& path, const std::string& base_link, const std::string& tip_link);

}  // namespace phri
