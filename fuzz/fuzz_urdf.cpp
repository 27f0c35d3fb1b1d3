// URDF robots: read the chain from base to right_hand (the Sawyer's names, which the seeds use)
// and evaluate its kinematics at zero.
#include "fuzz_input.hpp"
#include "phri/core/error.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const phri::RobotModel robot = phri::ReadUrdf(fuzz::File(data, size, ".urdf"), "base", "right_hand");
    phri::RobotWorkspace ws(robot);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_joints());
    phri::CalcRobotKinematics(robot, ws, q);
    (void)phri::CalcInverseDynamics(robot, ws, q, q, q);
  } catch (const phri::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
