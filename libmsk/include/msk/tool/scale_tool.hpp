#pragma once
/// @file
/// OpenSim's ScaleTool (docs/scaling.md): the generic model and its marker set
/// (GenericModelMaker), scaled by manual factors and marker-pair measurements (ModelScaler),
/// then its unfixed markers placed on the static trial (MarkerPlacer).

#include <optional>
#include <string>

#include "msk/model/model.hpp"
#include "msk/scale/model_scaling.hpp"
#include "msk/tool/tool_run.hpp"

namespace msk {

struct ScaleToolSettings {
  std::string setup_file;             ///< OpenSim ScaleTool setup (.xml), required
  std::string output_model;           ///< the final model: placed when marker placement applies, else scaled (overrides the setup's)
  bool marker_placement_only = false;  ///< skip the ModelScaler: place markers on the generic model as it is
  std::string results_dir;             ///< when set, every output the setup names goes here (its file name kept)
  std::string scaled_model;            ///< the ModelScaler's output model (overrides the setup's output_model_file; written at this path even with results_dir)
};

struct ScaleToolRun : ToolRun {
  std::vector<BodyScale> scales;  ///< applied (ground and every body, 1 where nothing scaled it)
  Model scaled;                   ///< after the ModelScaler (the generic model when it did not apply)
  Model placed;                   ///< after the MarkerPlacer (== scaled when it did not apply)
  Eigen::VectorXd static_pose;    ///< the MarkerPlacer's pose (rad, m); empty when it did not apply
};

/// Runs the steps the setup applies and returns their outputs (each under the setup's file
/// name, `-o` for the final model): scaled model, scale set, placed model, static pose
/// (.mot, radians, OpenSim's states layout), marker set. Warnings (a measurement left out, a
/// marker not moved) go to callbacks.warn. Throws ParseError / std::invalid_argument for bad
/// or missing inputs.
ScaleToolRun RunScaleTool(const ScaleToolSettings& settings, const ToolCallbacks& callbacks = {});

}  // namespace msk
