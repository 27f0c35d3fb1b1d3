#pragma once
/// @file
/// OpenSim's MuscleAnalysis: muscle-tendon lengths and moment arms along a motion
/// (docs/requirements.md §2), optionally the fibre and tendon state at a given activation.

#include <optional>
#include <string>
#include <vector>

#include "msk/tool/tool_run.hpp"

namespace msk {

struct MuscleAnalysisToolSettings {
  std::string model_file, coordinates_file, output_folder;
  std::vector<std::string> muscles;  ///< default: all
  /// Also the static fibre-tendon equilibrium at this activation (fibre at rest): FiberLength,
  /// NormalizedFiberLength, PennationAngle, TendonForce, ActiveFiberForce, PassiveFiberForce.
  std::optional<double> activation;
  /// The moment arms OpenSim applies (its computeMomentArm, docs/moment_arms.md) instead of −dL/dq.
  bool opensim_moment_arms = false;
  /// How wrapped paths are computed: "opensim" (the lengths OpenSim 4.6 reports), "opensim-path"
  /// (the same path's true length) or "shortest" (geodesics over every surface).
  std::string paths = "opensim";
};

/// <model>_MuscleAnalysis_Length.sto, one <model>_MuscleAnalysis_MomentArm_<coordinate>.sto
/// per independent coordinate, and the fibre states with `activation`, in output_folder.
ToolRun RunMuscleAnalysisTool(MuscleAnalysisToolSettings settings, const ToolCallbacks& callbacks = {});

}  // namespace msk
