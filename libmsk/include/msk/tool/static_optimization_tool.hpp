#pragma once
/// @file
/// Static optimisation as a tool (docs/requirements.md §6, thesis eq 5.5), with OpenSim's
/// AnalyzeTool + StaticOptimization setup: muscle activations and forces per frame from a
/// motion and external loads, optionally with some activations held (the grip-strength override).

#include <optional>
#include <string>
#include <vector>

#include "msk/tool/tool_run.hpp"

namespace msk {

/// The tool's settings. Anything left unset (empty, nullopt) is taken from `setup_file` when
/// one is given (a setup implies the "opensim" objective); set values override the setup.
struct StaticOptimizationToolSettings {
  std::string setup_file;  ///< OpenSim AnalyzeTool setup with a StaticOptimization (.xml), optional
  std::string model_file, coordinates_file, external_loads_file, output_folder;
  std::string fixed_activations_file;  ///< .sto: time + actuator columns to hold, optional
  std::optional<std::string> objective;     ///< "torque" (default without a setup) or "opensim"
  std::optional<std::string> force_model;   ///< "flv" (default) or "ideal"
  std::optional<double> exponent;           ///< p of the cost sum a^p, default 2
  std::optional<double> lowpass_cutoff;     ///< Hz; negative: none
  std::optional<int> every;                 ///< solve every K-th frame
  std::optional<std::vector<double>> time_range;
  std::optional<std::vector<std::string>> force_set_files;  ///< ForceSet files joining the model's actuators
  std::vector<std::string> reserves;        ///< "coordinate=optimal_force"
  double skip_below = 0.1;                  ///< torque objective: |tau| below which a coordinate is left free, N m
  bool coordinate_limit_forces = true;
};

/// Runs ID on the solved frames, then SO frame by frame. Returns the activation, force and
/// status tables (<prefix>_StaticOptimization_*.sto in output_folder; prefix: the setup's name,
/// else the model's). Unsolved frames are reported through the callbacks' warnings and counted
/// in `failed`; the status table says which.
ToolRun RunStaticOptimizationTool(StaticOptimizationToolSettings settings, const ToolCallbacks& callbacks = {});

}  // namespace msk
