#pragma once
/// @file
/// The load on the person's hand over a trial (docs/requirements.md §8, thesis §4.5): robot joint states on
/// the robot clock (100 Hz on Sawyer) and force-torque readings on the sensor clock (125 Hz),
/// joined on the robot clock. Joint speeds and accelerations are the derivatives of a natural
/// cubic spline through the joint positions; the readings are resampled by natural cubic spline;
/// the handle's weight and inertial load are removed (hand_wrench.hpp); the result is the
/// reaction on the hand, about the grip point, optionally re-expressed in another frame (the
/// musculoskeletal model's ground).

#include <Eigen/Core>

#include "phri/handle/handle.hpp"
#include "phri/robot/robot_model.hpp"

namespace phri {

struct HandLoadOptions {
  Transform X_GW = Transform::Identity();  ///< the robot's world W in the output frame G
  bool segment = false;                    ///< keep only the movement (endpoint speed threshold)
  double start_speed = 0.025, end_speed = 0.025;  ///< m/s (thesis §4.5: 2.5 cm/s)
};

/// One row per kept robot sample; force, point and torque in G; torque about the point.
struct HandLoadTrajectory {
  Eigen::VectorXd time;
  Eigen::MatrixXd force, point, torque;  ///< num_samples x 3
  Eigen::MatrixXd endpoint;              ///< num_samples x 3, the endpoint origin in G
  Eigen::VectorXd endpoint_speed;        ///< m/s
  int first_sample = 0;                  ///< index of the first kept robot sample
  int dropped_outside_wrench = 0;        ///< robot samples outside the sensor's time span
};

/// robot_time (size N, increasing), joints (N x num_joints, rad); wrench_time (size M,
/// increasing), readings (M x 6: fx fy fz tx ty tz in the sensor frame). Throws
/// std::invalid_argument for mismatched sizes, non-increasing times or no overlap.
HandLoadTrajectory CalcHandLoadTrajectory(const RobotModel& robot, const HandleDescription& handle,
                                          const Eigen::Ref<const Eigen::VectorXd>& robot_time,
                                          const Eigen::Ref<const Eigen::MatrixXd>& joints,
                                          const Eigen::Ref<const Eigen::VectorXd>& wrench_time,
                                          const Eigen::Ref<const Eigen::MatrixXd>& readings, const HandLoadOptions& options = {});

}  // namespace phri
