#pragma once
// A robot-only interaction recording written as a trial (trial.json + robot_joints.sto +
// wrench.sto): what a lab's robot log of a person moving the handle holds, for pHRIP's
// training and inference on files (phri-mp train/infer/eval). Generated interactions
// (phri-mp evaluate --write-trials) are written this way, with their truth, so that the
// file-based pipeline can be checked against the in-memory evaluation.

#include <Eigen/Core>
#include <string>

namespace trial {

struct InteractionRecording {
  std::string robot_model;  ///< URDF; the manifest names it by its absolute path
  std::string base_link = "base", tip_link = "right_hand";
  double rate = 100;        ///< Hz, the robot's clock
  Eigen::VectorXd time;     ///< s, size N, increasing
  Eigen::MatrixXd joints;   ///< N x num_joints, rad, as measured
  Eigen::MatrixXd force;    ///< N x 3, the hand's push on the handle in the robot's world, N
  /// N x 3 (optional): the true grip point in the robot's world, m (truth "grip_point")
  Eigen::MatrixXd truth;
  /// The manifest marks [time[0], time[N-1]] as the movement (a recording cut to it), instead of
  /// leaving the reader to find where the endpoint moves faster than 2.5 cm/s.
  bool whole_movement = true;
};

/// Writes `folder`/{trial.json, robot_joints.sto, wrench.sto, handle.json[, truth_grip_point.sto]}
/// all or none. The handle is massless with its grip point at the robot's tip (the forces are
/// the hand's own), so the sensor reads the hand's force in the tip frame; the wrench is on
/// the robot's clock. Throws std::invalid_argument for sizes that do not fit the robot.
void WriteInteractionRecording(const std::string& folder, const InteractionRecording& recording);

}  // namespace trial
