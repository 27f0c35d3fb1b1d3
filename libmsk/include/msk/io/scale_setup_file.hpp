#pragma once
/// @file
/// OpenSim's ScaleTool setup file (GenericModelMaker, ModelScaler, MarkerPlacer) and its scale
/// set file (output_scale_file). Paths are resolved against the setup file's folder.

#include <string>
#include <vector>

#include "msk/io/ik_setup_file.hpp"
#include "msk/scale/measurement.hpp"
#include "msk/scale/model_scaling.hpp"

namespace msk {

struct ScaleSetup {
  std::string name;
  double mass = -1;  ///< kg: the scaled model's total mass; ≤ 0 keeps the masses as scaled
  // GenericModelMaker
  std::string model_file, marker_set_file;
  // ModelScaler
  bool scale_apply = true;
  std::vector<std::string> scaling_order;  ///< "measurements", "manualScale", in order
  std::vector<Measurement> measurements;
  std::vector<BodyScale> manual_scales;  ///< the applied <Scale> entries
  std::string scale_marker_file;
  bool has_scale_time_range = false;
  double scale_start = -1, scale_end = -1;
  bool preserve_mass_distribution = false;
  std::string scaled_model_file, scale_file;  ///< output_model_file, output_scale_file
  // MarkerPlacer
  bool place_apply = true;
  std::vector<IkSetupTask> tasks;
  std::string place_marker_file, coordinate_file;
  bool has_place_time_range = false;
  double place_start = -1, place_end = -1;
  std::string motion_file, placed_model_file, marker_set_output_file;  ///< output_motion/model/marker_file
  double max_marker_movement = -1;
};

/// Throws ParseError (file and line) for malformed XML, a missing ScaleTool, a measurement axis
/// other than X, Y, Z, a marker pair without two names, a <Scale> without three factors, or a
/// scaling_order entry other than measurements and manualScale.
ScaleSetup ReadScaleSetup(const std::string& path);

/// A ScaleSet document as OpenSim's ModelScaler writes it: one <Scale> per segment, numbers exact.
std::string FormatScaleSet(const std::vector<BodyScale>& scales);
/// Reads one (the manual ScaleSet of a setup written separately, or a written scale file).
std::vector<BodyScale> ReadScaleSet(const std::string& path);

}  // namespace msk
