#pragma once
/// @file
/// OpenSim's InverseDynamicsTool setup file, as msk-id reads it. Paths are resolved against
/// the setup file's folder.

#include <string>
#include <vector>

namespace msk {

struct IdSetup {
  std::string model_file, coordinates_file, external_loads_file, output_gen_force_file, results_directory;  ///< "" when unset
  double lowpass_cutoff = -1;  ///< Hz, negative: no filtering
  bool has_time_range = false;
  double time_start = 0, time_end = 0;
  std::vector<std::string> forces_to_exclude;  ///< e.g. "Muscles", "All"
};

/// Throws ParseError with file and line for malformed XML or a missing InverseDynamicsTool.
IdSetup ReadIdSetup(const std::string& path);

}  // namespace msk
