#include "trial/interaction.hpp"

#include "msk/core/error.hpp"
#include "msk/io/storage_file.hpp"
#include "phri/handle/hand_load_trajectory.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"

namespace trial {

TrialInteraction ReadTrialInteraction(const TrialManifest& man) {
  const phri::RobotModel robot = phri::ReadUrdf(man.Path(man.robot_model), man.base_link, man.tip_link);
  const phri::HandleDescription handle = phri::ReadHandle(man.Path(man.handle));
  const msk::Table joints = msk::ReadStorage(man.Path(man.robot_joints)), wrench = msk::ReadStorage(man.Path(man.wrench));
  Eigen::MatrixXd q(joints.num_frames(), robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) {
    const int c = joints.FindColumn(robot.joints[static_cast<size_t>(j)].name);
    if (c < 0) throw msk::ParseError(man.Path(man.robot_joints), "no column for robot joint '" + robot.joints[static_cast<size_t>(j)].name + "'");
    q.col(j) = joints.values.col(c);
  }
  Eigen::MatrixXd readings(wrench.num_frames(), 6);
  const char* labels[] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  for (int k = 0; k < 6; ++k) readings.col(k) = wrench.values.col(wrench.GetColumn(labels[k]));
  phri::HandLoadOptions o;
  o.segment = true;  // the movement: endpoint speed above 2.5 cm/s
  const phri::HandLoadTrajectory load = phri::CalcHandLoadTrajectory(robot, handle, joints.time, q, wrench.time, readings, o);
  if (load.time.size() < 4) throw msk::ParseError(man.Path(man.robot_joints), "no movement above 2.5 cm/s in the robot's trajectory");
  TrialInteraction t;
  t.time = load.time;
  t.position = load.point.leftCols(2);
  t.force = -load.force.leftCols(2);  // the load is the reaction on the hand; the hand pushes the opposite way
  return t;
}

}  // namespace trial
