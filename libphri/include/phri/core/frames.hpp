#pragma once
/// @file
/// Frame letters of libphri's monogram notation (docs/style.md §3):
///   W  world (the robot's base link frame in this library)
///   B  a moving body of the robot (the child link of a joint)
///   E  the endpoint (tip) frame, e.g. Sawyer's right_hand
///   S  the force-torque sensor
///   H  the handle
/// Spatial vectors are 6-vectors; which half comes first is stated where they are used.

#include <Eigen/Geometry>

namespace phri {
using Transform = Eigen::Isometry3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
}  // namespace phri
