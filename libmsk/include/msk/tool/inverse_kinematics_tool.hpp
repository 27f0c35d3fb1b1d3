#pragma once
/// @file
/// OpenSim's InverseKinematicsTool: joint angles from marker trajectories, frame by frame
/// (docs/requirements.md §4), with its setup file's marker and coordinate tasks.

#include <optional>
#include <string>
#include <vector>

#include "msk/tool/tool_run.hpp"

namespace msk {

/// The tool's settings. Anything left unset (empty, nullopt) is taken from `setup_file` when
/// one is given; set values override the setup.
struct InverseKinematicsToolSettings {
  std::string setup_file;  ///< OpenSim IK setup (.xml), optional
  std::string model_file, marker_file, output_file;
  std::string errors_file;                        ///< default: <output stem>_ik_marker_errors.sto
  std::string coordinate_file;                    ///< the coordinates from_file tasks follow (default: the setup's <coordinate_file>)
  std::vector<std::string> weights;               ///< "marker=w" over the setup's tasks (0 leaves a marker out)
  std::vector<std::string> lock;                  ///< "coordinate=value" held (degrees for rotations)
  std::optional<std::vector<double>> time_range;  ///< first and last time, s
  int max_iterations = 100;                       ///< Levenberg-Marquardt iterations per frame
};

/// Solves every frame inside the time range, warm-started from the previous one. Returns the
/// motion (.mot, degrees, OpenSim layout) and the per-frame marker errors with a status column;
/// frames that did not converge are counted in `failed`.
ToolRun RunInverseKinematicsTool(InverseKinematicsToolSettings settings, const ToolCallbacks& callbacks = {});

}  // namespace msk
