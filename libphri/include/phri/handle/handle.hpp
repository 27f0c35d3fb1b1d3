#pragma once
/// @file
/// The handle the person holds and the force-torque sensor between it and the robot endpoint
/// (docs/requirements.md §8, thesis §4.5): where the sensor sits on the endpoint, the handle's inertia, and
/// the grip point — the point of the handle the hand's load is applied at.
///
/// Sign convention of a sensor reading: the wrench the handle (tool side) exerts on the sensor,
/// expressed in the sensor frame S, moment about S's origin. A still handle with nobody holding
/// it therefore reads its own weight: f_S = m g (in S), τ_S = c × m g.

#include <Eigen/Core>
#include <string>

#include "phri/core/frames.hpp"

namespace phri {

struct HandleDescription {
  std::string name;
  Transform X_ES = Transform::Identity();  ///< sensor frame S in the robot endpoint frame E
  double mass = 0;                          ///< kg, everything distal to the sensor's gauge
  Eigen::Vector3d mass_center{0, 0, 0};     ///< m, in S
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg·m², about the mass centre, in S
  Eigen::Vector3d grip_point{0, 0, 0};      ///< m, in S
};

/// A wrench in W axes with its moment about a stated point: force first, then moment.
struct Wrench {
  Eigen::Vector3d force{0, 0, 0};   ///< N
  Eigen::Vector3d torque{0, 0, 0};  ///< N·m, about `point`
  Eigen::Vector3d point{0, 0, 0};   ///< m, in W
};

/// The same wrench with its moment taken about another point: τ_Q = τ_P + (P − Q) × f.
Wrench ShiftWrench(const Wrench& w, const Eigen::Vector3d& new_point);

}  // namespace phri
