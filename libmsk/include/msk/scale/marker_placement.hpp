#pragma once
/// @file
/// OpenSim's MarkerPlacer (docs/scaling.md §3): the model posed by inverse kinematics on the
/// static trial averaged over a time range, then every marker that is not fixed moved to where
/// the trial has it, expressed in its body.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/ik/marker_ik.hpp"
#include "msk/model/model.hpp"
#include "msk/scale/measurement.hpp"

namespace msk {

struct PlacementMarkerTask {
  std::string marker;
  double weight = 1;
};

struct PlacementCoordinateTask {
  std::string coordinate;
  double weight = 1;
  bool manual = false;  ///< hold at `value` (rad or m); otherwise at the coordinate's default value
  double value = 0;
};

struct MarkerPlacementOptions {
  double start = 0, end = 0;  ///< s; narrowed to the trial's time span
  bool move_markers = true;
  double max_marker_movement = -1;  ///< m; when > 0, a marker moving more (along an axis) over the averaged frames is noted
  IkOptions ik;
};

struct MarkerPlacement {
  Model model;                     ///< the markers not in the trial removed, the unfixed ones moved
  Eigen::VectorXd q;               ///< the static pose (rad, m), couplers applied
  IkFrameResult fit;               ///< the pose's marker errors
  std::vector<std::string> notes;  ///< markers removed, markers not moved (missing in the trial)
};

/// OpenSim's procedure: the trial's rows with start ≤ t ≤ end averaged as they are (a marker
/// missing in one of them is missing) are the IK targets, solved from the default pose with the
/// tasks' weights (`markers`, 0 for a task that does not apply; a marker no task names weighs 1, as in OpenSim); the frames from the last at or before `start` to the first at or
/// after `end`, each marker averaged over the frames that have it, are where unfixed markers go.
/// Throws std::invalid_argument when end ≤ start, no task marker is in both the model and the
/// trial, or a task names a marker or coordinate the model lacks.
MarkerPlacement PlaceMarkers(const Model& model, const MarkerSamples& trial, const std::vector<PlacementMarkerTask>& markers,
                             const std::vector<PlacementCoordinateTask>& coordinates, const MarkerPlacementOptions& options);

}  // namespace msk
