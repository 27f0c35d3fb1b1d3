#pragma once
/// @file
/// The thesis' experiment model from MoBL-ARMS 4.1 in one step (seed §5.1 modification 1,
/// §5.3.6, Appendix A; docs/scaling.md §4): scaled to the participant's humerus and forearm,
/// de Leva mass properties on the humerus, radius and hand and 1e-8 on every other body, the
/// thorax, pronation/supination and deviation locked, and the muscles that act on none of the
/// five remaining degrees of freedom removed (FDP and EDC kept for the grip).

#include <string>
#include <vector>

#include "msk/model/model.hpp"
#include "msk/scale/segment_inertia.hpp"

namespace msk {

struct ThesisArmInputs {
  double humerus_length = 0;  ///< m, shoulder to elbow joint centre
  double forearm_length = 0;  ///< m, elbow to wrist joint centre (the ulna's; the radius follows it)
  double hand_length = 0.08;  ///< m, wrist joint centre to the third metacarpale (a typical adult value; measure it)
  double body_mass = 0;       ///< kg
  Sex sex = Sex::kMale;
};

struct ThesisArm {
  Model model;
  double humerus_factor = 1, forearm_factor = 1;  ///< the uniform scale factors applied
  std::vector<std::string> removed_muscles;
};

/// Needs MoBL-ARMS' bodies, joints and coordinates (humerus, ulna, radius, hand; shoulder2,
/// elbow, radiocarpal; elv_angle, shoulder_elv, shoulder_rot, elbow_flexion, flexion, pro_sup,
/// deviation); throws std::invalid_argument naming what is missing or a non-positive input.
ThesisArm MakeThesisArm(const Model& mobl, const ThesisArmInputs& inputs);

/// A segment's length at the default pose: from the proximal joint's frame on the segment it
/// moves (child frame) to the distal joint's frame on the segment that carries it (parent frame).
double JointCentreDistance(const Model& model, const std::string& proximal_joint, const std::string& distal_joint);

}  // namespace msk
