#pragma once
/// @file
/// Actuators of an OpenSim model that are not muscles: what the file says about them. They
/// apply force = control · optimal_force; with no controller (the analyses here) the control is
/// what static optimisation chooses, and inverse dynamics applies none of them.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "msk/model/muscle_description.hpp"

namespace msk {

enum class ActuatorType {
  kCoordinate,  ///< CoordinateActuator: a generalized force on one coordinate
  kPoint,       ///< PointActuator: a force at a point of a body along a direction
  kTorque,      ///< TorqueActuator: equal and opposite torques on two bodies about an axis
  kPath,        ///< PathActuator: a tension along a GeometryPath
};
const char* to_string(ActuatorType type);

struct Actuator {
  std::string name;
  ActuatorType type = ActuatorType::kCoordinate;
  double optimal_force = 1.0;  ///< N or N·m per unit control
  double min_control = -std::numeric_limits<double>::infinity();
  double max_control = std::numeric_limits<double>::infinity();
  bool applies_force = true;
  int coordinate = -1;  ///< kCoordinate
  // kPoint: force optimal_force·control·direction at `point`, of body `body`. The point is in
  // the body's frame unless point_is_global (ground), the direction in ground if
  // force_is_global, else in the body's frame.
  int body = -1;
  Eigen::Vector3d point{0, 0, 0};
  bool point_is_global = false;
  Eigen::Vector3d direction{1, 0, 0};
  bool force_is_global = false;
  // kTorque: torque optimal_force·control·axis on body_a, its opposite on body_b; the axis
  // is in ground if torque_is_global, else in body_a's frame.
  int body_a = -1, body_b = -1;
  Eigen::Vector3d axis{0, 0, 1};
  bool torque_is_global = true;
  PathDescription path;  ///< kPath
  int source_line = 0;
};

}  // namespace msk
