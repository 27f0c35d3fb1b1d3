#pragma once
// The points of the hand that its grip on the robot's handle pins, shared by the trial
// simulator (which makes the arm follow the handle) and the trial analysis (which holds the
// hand where the robot reports the handle): the hand's Handle marker, and with a firm grip
// two more, 5 cm along the hand's x and y, so that the hand's whole pose is pinned.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/model/model.hpp"

namespace trial {

/// The forearm muscles whose activation the grip model sets (thesis §5.3.6, Table 5.3): FDP and
/// EDC, four compartments each.
inline const std::vector<std::string> kGripMuscles = {"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"};

/// In the hand body's frame.
std::vector<Eigen::Vector3d> GripPoints(const msk::Model& arm, int handle_marker, bool firm);

/// Appends the points to `arm` as markers on `hand_body` named prefix0, prefix1, …; returns
/// their marker indices.
std::vector<int> AddGripMarkers(msk::Model& arm, int hand_body, const std::vector<Eigen::Vector3d>& points, const std::string& prefix);

}  // namespace trial
