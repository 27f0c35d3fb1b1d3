#pragma once
/// @file
/// OpenSim's AnalyzeTool setup with a StaticOptimization analysis, as msk-so reads it. Paths are
/// resolved against the setup file's folder.

#include <string>
#include <vector>

namespace msk {

struct SoSetup {
  std::string model_file, coordinates_file, external_loads_file, results_directory;  ///< "" when unset
  std::string name;                 ///< the AnalyzeTool's name (OpenSim's output prefix)
  double lowpass_cutoff = -1;       ///< Hz, negative: no filtering
  double initial_time = 0, final_time = 0;
  bool has_time_range = false;
  double activation_exponent = 2;
  bool use_muscle_physiology = true;
  int step_interval = 1;
  /// AnalyzeTool's force_set_files (resolved) and replace_force_set: forces to add to the
  /// model's (reserve actuators), or to use in place of them.
  std::vector<std::string> force_set_files;
  bool replace_force_set = false;
};

/// Throws ParseError with file and line for malformed XML, a missing AnalyzeTool or a missing
/// StaticOptimization analysis.
SoSetup ReadSoSetup(const std::string& path);

}  // namespace msk
