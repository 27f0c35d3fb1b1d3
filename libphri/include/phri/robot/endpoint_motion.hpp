#pragma once
/// @file
/// Velocity and acceleration of the endpoint frame E from joint positions, velocities and
/// accelerations: what the handle compensation (handle/) needs to remove the handle's own
/// inertial load from a force-torque reading.

#include <Eigen/Core>

#include "phri/robot/robot_model.hpp"

namespace phri {

/// Motion of a frame in W: angular velocity and acceleration of the frame, and the classical
/// (not spatial) velocity and acceleration of its origin, all in W axes.
struct FrameMotion {
  Eigen::Vector3d w{0, 0, 0};      ///< rad/s
  Eigen::Vector3d v{0, 0, 0};      ///< m/s, of the origin
  Eigen::Vector3d alpha{0, 0, 0};  ///< rad/s²
  Eigen::Vector3d a{0, 0, 0};      ///< m/s², of the origin
};

/// Motion of E at (q, v, a); also updates the poses in ws as CalcRobotKinematics does.
/// Propagates outward from the base: for a revolute joint with world axis z_i at origin o_i,
///   ω_i = ω_p + z_i q̇_i,  α_i = α_p + z_i q̈_i + ω_p × z_i q̇_i,
/// and the origin of body i moves as a point of its parent, v_i = v_p + ω_p × r,
///   a_i = a_p + α_p × r + ω_p × (ω_p × r), with r = o_i − o_p (prismatic joints add their axis
/// terms, including the Coriolis term 2 ω_p × z_i q̇_i).
FrameMotion CalcEndpointMotion(const RobotModel& model, RobotWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a);

/// Motion of a point or frame rigidly attached to a moving frame, offset r (in W) from its origin.
FrameMotion ShiftFrameMotion(const FrameMotion& m, const Eigen::Vector3d& r_W);

}  // namespace phri
