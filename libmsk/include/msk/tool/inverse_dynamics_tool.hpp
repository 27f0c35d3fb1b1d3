#pragma once
/// @file
/// OpenSim's InverseDynamicsTool: generalized forces for every coordinate from a motion and
/// external loads (docs/requirements.md §5), its setup file and its forces_to_exclude groups.

#include <optional>
#include <string>
#include <vector>

#include "msk/tool/tool_run.hpp"

namespace msk {

/// The tool's settings. Anything left unset (empty, nullopt) is taken from `setup_file` when
/// one is given; set values override the setup, as command-line flags do.
struct InverseDynamicsToolSettings {
  std::string setup_file;  ///< OpenSim InverseDynamicsTool setup (.xml), optional
  std::string model_file, coordinates_file, external_loads_file, output_file;
  std::optional<double> lowpass_cutoff;                     ///< Hz; negative: no filtering
  std::optional<std::vector<double>> time_range;            ///< first and last time, s
  std::optional<std::vector<std::string>> forces_to_exclude;  ///< names or groups (Muscles, Actuators, All)
  bool coordinate_limit_forces = true;
  /// Exact velocity terms where one coordinate drives several rotations of a joint (Rajagopal
  /// 2016's knees), instead of OpenSim 4.6's (docs/inverse_dynamics.md).
  bool exact_coupled_rotations = false;
};

/// Reads the inputs, runs inverse dynamics over the frames of the time range and returns the
/// generalized-force table (output_file). Throws ParseError / std::invalid_argument for bad or
/// missing inputs; warnings name the model's forces that are not applied.
ToolRun RunInverseDynamicsTool(InverseDynamicsToolSettings settings, const ToolCallbacks& callbacks = {});

}  // namespace msk
