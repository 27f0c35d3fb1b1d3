#pragma once
// What a coupled trial says about the person's intent, in the robot's world: the handle's
// grip point (robot FK on the robot clock), the robot's joint angles, and the force the hand
// applies to the handle (the sensor's readings with the handle's own weight and inertia
// removed), over the movement only (endpoint speed above 2.5 cm/s, thesis §4.5, or the
// manifest's "movement" window). pHRIP learns from (`phri-mp train --trials`) and infers from
// (`phri-mp infer`, `msk-trial --intent-model`) one of three spaces of these records
// (IntentSpace): the grip point in 3-D, the grip point in the horizontal plane, or the joint
// angles (pHRIP-q, thesis §4.6.2), each with the hand's force in 3-D or in the plane.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "phri/handle/handle.hpp"
#include "phri/mp/phrip.hpp"
#include "phri/robot/robot_model.hpp"
#include "trial/manifest.hpp"

namespace trial {

struct TrialInteraction {
  Eigen::VectorXd time;      ///< s, robot clock, the movement only
  Eigen::MatrixXd position;  ///< N x 3, grip point in the robot's world, m
  Eigen::MatrixXd force;     ///< N x 3, the hand's push on the handle in the robot's world, N
  Eigen::MatrixXd joints;    ///< N x num_joints, the robot's joint angles, rad
  /// N x 3, the true grip point when the manifest's truth names "grip_point" (a generated
  /// trial); empty otherwise. Scores compare with it where it exists, else with `position`.
  Eigen::MatrixXd truth;
  std::shared_ptr<const phri::RobotModel> robot;  ///< for the grip point of joint trajectories
  phri::HandleDescription handle;

  /// The grip point (N x 3, robot world) of a joint trajectory (N x num_joints), through the
  /// robot's forward kinematics and the handle.
  Eigen::MatrixXd GripPath(const Eigen::Ref<const Eigen::MatrixXd>& joint_path) const;
};

/// Reads the manifest's robot, handle, joints and wrench (and the truth's grip point). Throws
/// msk::ParseError naming the file when a joint column is missing or the movement cannot be found.
TrialInteraction ReadTrialInteraction(const TrialManifest& manifest);

/// Which records a pHRIP model uses: positions are the grip point (x, y, z; x, y when planar)
/// or the robot's joint angles; forces fx, fy, fz (fx, fy when planar). A joint-space model is
/// scored through the grip point, in the plane when planar.
struct IntentSpace {
  bool joints = false;
  bool planar = false;
};

/// The space of a model from its labels: positions x, y(, z) are the grip point, any other
/// names the robot's joints; forces fx, fy without fz are planar. Throws std::invalid_argument
/// for labels that fit none (e.g. x, y, z positions with planar forces).
IntentSpace SpaceOf(const std::vector<std::string>& position_labels, const std::vector<std::string>& force_labels);
/// The labels a model in `space` gets for a trial's records.
void SpaceLabels(const IntentSpace& space, const phri::RobotModel& robot, std::vector<std::string>& position_labels,
                 std::vector<std::string>& force_labels);
/// "cartesian" (3-D grip point), "planar" or "joints" / "joints-planar"; std::invalid_argument otherwise.
IntentSpace ParseIntentSpace(const std::string& name);

/// The trial as a demonstration in `space` (positions and forces on the robot clock).
phri::PhripDemonstration Demonstration(const TrialInteraction& t, const IntentSpace& space);

}  // namespace trial
