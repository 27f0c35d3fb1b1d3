#pragma once
// The subcommands of phri-robot, one function each; main.cpp holds the flags.

#include <string>
#include <vector>

namespace phri_robot {

struct Inputs {
  std::string robot, base = "base", tip = "right_hand", joints, velocities, accelerations, xdot, output;
  double lambda = 0.1;
  // admittance
  std::string forces;
  std::vector<double> initial;
  double gain = 0.025, angular_gain = 0, dt = 0.01, velocity_fraction = 1;
  // hand-load
  std::string wrench, handle, body = "hand";
  std::vector<double> base_in_ground;  // x y z roll pitch yaw
  bool segment = false;
  double start_speed = 0.025, end_speed = 0.025;
};

enum class Kinematics { kPose, kJacobian, kRnea, kGravity, kDls };

void RunKinematics(const Inputs& in, Kinematics what);
/// Returns a one-line summary for the log.
std::string RunAdmittance(const Inputs& in);
std::string RunHandLoad(const Inputs& in);

}  // namespace phri_robot
