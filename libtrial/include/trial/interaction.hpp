#pragma once
// What a coupled trial says about the person's intent, in the robot's world: the handle's
// grip point (robot FK on the robot clock) and the force the hand applies to the handle (the
// sensor's readings with the handle's own weight and inertia removed), over the movement only
// (endpoint speed above 2.5 cm/s, thesis §4.5). The planar x, y components are what pHRIP
// learns from (`phri-mp train --trials`) and infers from (`phri-mp infer`, `msk-trial
// --intent-model`): the trial's robot_joints.sto (100 Hz) and wrench.sto (125 Hz) are the
// demonstration.

#include <Eigen/Core>

#include "trial/manifest.hpp"
#include "phri/mp/phrip.hpp"

namespace trial {

struct TrialInteraction {
  Eigen::VectorXd time;      ///< s, robot clock, the movement only
  Eigen::MatrixXd position;  ///< N x 2, grip point x, y in the robot's world, m
  Eigen::MatrixXd force;     ///< N x 2, the hand's push on the handle, x, y in the robot's world, N
};

/// Reads the manifest's robot, handle, joints and wrench. Throws msk::ParseError naming the
/// file when a joint column is missing or the movement cannot be found.
TrialInteraction ReadTrialInteraction(const TrialManifest& manifest);

inline phri::PhripDemonstration Demonstration(const TrialInteraction& t) { return {t.position, t.force}; }

}  // namespace trial
