#pragma once
/// @file
/// A serial robot arm from a base link to a tip link (docs/requirements.md §8): the fixed placement of every
/// joint, its axis and limits, and the inertia of every moving body with everything rigidly
/// attached to it folded in. Immutable; per-call results live in a RobotWorkspace.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "phri/core/frames.hpp"

namespace phri {

enum class RobotJointType { kRevolute, kPrismatic };

struct RobotJoint {
  std::string name;
  RobotJointType type = RobotJointType::kRevolute;
  Transform X_PJ = Transform::Identity();  ///< joint frame in the previous moving body (or W)
  Eigen::Vector3d axis{0, 0, 1};           ///< unit, in the joint frame (= child body frame)
  double lower = 0, upper = 0;             ///< rad or m
  double velocity_limit = 0;               ///< rad/s or m/s
  double effort_limit = 0;                 ///< N·m or N
};

/// Inertia of a moving body, about and in its own frame B.
struct RobotBodyInertia {
  double mass = 0;                       ///< kg
  Eigen::Vector3d mass_center{0, 0, 0};  ///< m, in B
  Eigen::Matrix3d inertia_about_mass_center = Eigen::Matrix3d::Zero();  ///< kg·m², in B
};

struct RobotModel {
  std::string name;
  std::string base_link, tip_link;
  std::vector<RobotJoint> joints;        ///< base to tip; joint i moves body i
  std::vector<RobotBodyInertia> bodies;  ///< size num_joints
  Transform X_BE = Transform::Identity();  ///< tip frame E in the last moving body
  Eigen::Vector3d gravity{0, 0, -9.81};   ///< m/s², in W

  int num_joints() const { return static_cast<int>(joints.size()); }
  /// Index of a joint, or -1.
  int FindJoint(const std::string& name) const;
};

/// Per-thread results and scratch of the robot algorithms, sized once for its model.
struct RobotWorkspace {
  explicit RobotWorkspace(const RobotModel& model);
  const RobotModel* model = nullptr;
  std::vector<Transform> X_WB;  ///< body poses in W after CalcRobotKinematics
  Transform X_WE = Transform::Identity();  ///< endpoint pose in W
  // Recursive Newton–Euler scratch: spatial velocity, acceleration and force of each body,
  // in its own frame, angular part first.
  std::vector<Vector6d> v, a, f;
  std::vector<Matrix6d> spatial_inertia;  ///< about the body origin, in B (from the model)
  std::vector<Transform> X_PB;            ///< body pose in its parent body
  Eigen::VectorXd tau;                    ///< size num_joints
};

}  // namespace phri
