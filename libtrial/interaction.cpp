#include "trial/interaction.hpp"

#include <stdexcept>

#include "msk/core/error.hpp"
#include "msk/io/storage_file.hpp"
#include "phri/handle/hand_load_trajectory.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"

namespace trial {
namespace {

// The columns `labels` of a table, in that order; the file is named when one is missing.
Eigen::MatrixXd Columns(const msk::Table& t, const std::vector<std::string>& labels, const std::string& file, const char* what) {
  Eigen::MatrixXd out(t.num_frames(), static_cast<Eigen::Index>(labels.size()));
  for (size_t k = 0; k < labels.size(); ++k) {
    const int c = t.FindColumn(labels[k]);
    if (c < 0) throw msk::ParseError(file, std::string("no column for ") + what + " '" + labels[k] + "'");
    out.col(static_cast<Eigen::Index>(k)) = t.values.col(c);
  }
  return out;
}

}  // namespace

Eigen::MatrixXd TrialInteraction::GripPath(const Eigen::Ref<const Eigen::MatrixXd>& joint_path) const {
  if (!robot) throw std::invalid_argument("the trial has no robot to map joint angles to the grip point");
  if (joint_path.cols() != robot->num_joints())
    throw std::invalid_argument("a joint trajectory of " + std::to_string(joint_path.cols()) + " columns for a robot of " +
                                std::to_string(robot->num_joints()) + " joints");
  phri::RobotWorkspace ws(*robot);
  Eigen::MatrixXd out(joint_path.rows(), 3);
  for (Eigen::Index k = 0; k < joint_path.rows(); ++k) {
    phri::CalcRobotKinematics(*robot, ws, joint_path.row(k).transpose());
    // The grip point: in the sensor frame S, which the handle fixes in the endpoint frame E.
    out.row(k) = ((ws.X_WE * handle.X_ES) * handle.grip_point).transpose();
  }
  return out;
}

TrialInteraction ReadTrialInteraction(const TrialManifest& man) {
  auto robot = std::make_shared<phri::RobotModel>(phri::ReadUrdf(man.Path(man.robot_model), man.base_link, man.tip_link));
  const phri::HandleDescription handle = phri::ReadHandle(man.Path(man.handle));
  const msk::Table joints = msk::ReadStorage(man.Path(man.robot_joints)), wrench = msk::ReadStorage(man.Path(man.wrench));
  std::vector<std::string> joint_names;
  for (const phri::RobotJoint& j : robot->joints) joint_names.push_back(j.name);
  const Eigen::MatrixXd q = Columns(joints, joint_names, man.Path(man.robot_joints), "robot joint");
  const Eigen::MatrixXd readings = Columns(wrench, {"fx", "fy", "fz", "tx", "ty", "tz"}, man.Path(man.wrench), "the wrench");
  phri::HandLoadOptions o;
  o.segment = !man.has_movement;  // the movement: endpoint speed above 2.5 cm/s, unless the manifest gives it
  phri::HandLoadTrajectory load = phri::CalcHandLoadTrajectory(*robot, handle, joints.time, q, wrench.time, readings, o);
  int first = load.first_sample, count = static_cast<int>(load.time.size()), skip = 0;
  if (man.has_movement) {
    // The manifest's window, to a nanosecond (the times are printed, not computed).
    while (skip < count && load.time[skip] < man.movement_start - 1e-9) ++skip;
    int last = count - 1;
    while (last >= skip && load.time[last] > man.movement_end + 1e-9) --last;
    first += skip;
    count = last - skip + 1;
  }
  if (count < 4)
    throw msk::ParseError(man.Path(man.robot_joints), man.has_movement ? "fewer than 4 robot samples in the manifest's movement window"
                                                                       : "no movement above 2.5 cm/s in the robot's trajectory");
  TrialInteraction t;
  t.time = load.time.segment(skip, count);
  t.position = load.point.middleRows(skip, count);
  t.force = -load.force.middleRows(skip, count);  // the load is the reaction on the hand; the hand pushes the opposite way
  t.joints = q.middleRows(first, count);
  t.robot = std::move(robot);
  t.handle = handle;
  const auto truth = man.truth.find("grip_point");
  if (truth != man.truth.end()) {
    const std::string file = man.Path(truth->second);
    const msk::Table g = msk::ReadStorage(file);
    if (g.num_frames() != joints.num_frames())
      throw msk::ParseError(file, "the true grip point has " + std::to_string(g.num_frames()) + " rows; the robot's joints " +
                                      std::to_string(joints.num_frames()));
    t.truth = Columns(g, {"x", "y", "z"}, file, "the grip point").middleRows(first, count);
  }
  return t;
}

IntentSpace SpaceOf(const std::vector<std::string>& p, const std::vector<std::string>& f) {
  IntentSpace s;
  const std::vector<std::string> xy{"x", "y"}, xyz{"x", "y", "z"}, fxy{"fx", "fy"}, fxyz{"fx", "fy", "fz"};
  if (f == fxy) s.planar = true;
  else if (f != fxyz) throw std::invalid_argument("intent model: forces must be fx, fy, fz or fx, fy (planar)");
  if (p == xy || p == xyz) {
    if ((p == xy) != s.planar) throw std::invalid_argument("intent model: positions and forces must both be planar or both 3-D");
    return s;
  }
  for (const std::string& l : p)
    if (l == "x" || l == "y" || l == "z") throw std::invalid_argument("intent model: position labels mix the grip point's and joint names");
  s.joints = true;
  return s;
}

void SpaceLabels(const IntentSpace& s, const phri::RobotModel& robot, std::vector<std::string>& p, std::vector<std::string>& f) {
  p.clear();
  if (s.joints)
    for (const phri::RobotJoint& j : robot.joints) p.push_back(j.name);
  else p = s.planar ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
  f = s.planar ? std::vector<std::string>{"fx", "fy"} : std::vector<std::string>{"fx", "fy", "fz"};
}

IntentSpace ParseIntentSpace(const std::string& name) {
  if (name == "cartesian") return {false, false};
  if (name == "planar") return {false, true};
  if (name == "joints") return {true, false};
  if (name == "joints-planar") return {true, true};
  throw std::invalid_argument("intent space '" + name + "': use cartesian, planar, joints or joints-planar");
}

phri::PhripDemonstration Demonstration(const TrialInteraction& t, const IntentSpace& s) {
  const Eigen::Index dims = s.planar ? 2 : 3;
  return {s.joints ? t.joints : Eigen::MatrixXd(t.position.leftCols(dims)), t.force.leftCols(dims)};
}

}  // namespace trial
