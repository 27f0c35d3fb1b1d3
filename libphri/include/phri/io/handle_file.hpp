#pragma once
/// @file
/// Reads a handle description (JSON) — see models/sawyer/handle.json:
///   { "name": "...",
///     "sensor_in_endpoint": { "xyz": [x, y, z], "rpy": [roll, pitch, yaw] },   // m, rad (URDF convention)
///     "mass": kg, "mass_center": [x, y, z],                                     // in the sensor frame
///     "inertia": { "ixx": .., "iyy": .., "izz": .., "ixy": .., "ixz": .., "iyz": .. },  // about the mass centre
///     "grip_point": [x, y, z] }                                                 // in the sensor frame

#include <string>

#include "phri/handle/handle.hpp"

namespace phri {

/// Throws ParseError naming the file (and line/column for JSON syntax errors) for unreadable
/// files, missing or mistyped fields, negative mass, or an inertia that is not positive
/// semi-definite or violates the triangle inequality.
HandleDescription ReadHandle(const std::string& path);

}  // namespace phri
