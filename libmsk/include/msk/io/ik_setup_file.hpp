#pragma once
/// @file
/// OpenSim's InverseKinematicsTool setup file: what msk-ik needs from it so that existing
/// pipelines run unchanged. Paths are resolved against the setup file's folder.

#include <string>
#include <vector>

namespace msk {

struct IkSetupTask {
  std::string name;
  bool apply = true;
  double weight = 1;
  bool is_coordinate = false;
  std::string value_type = "default_value";  ///< coordinate tasks: default_value, manual_value, from_file
  double value = 0;                          ///< manual_value, in the file's units (degrees for rotations)
};

struct IkSetup {
  std::string name;
  std::string model_file, marker_file, coordinate_file, output_motion_file, results_directory;  ///< resolved, "" when unset
  bool has_time_range = false;
  double time_start = 0, time_end = 0;
  double accuracy = 1e-5;
  std::vector<IkSetupTask> tasks;
};

/// Throws ParseError with file and line for malformed XML, a missing InverseKinematicsTool,
/// a task without a name or a bad number.
IkSetup ReadIkSetup(const std::string& path);

}  // namespace msk
