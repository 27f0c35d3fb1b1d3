// msk-scale: OpenSim's ScaleTool (docs/scaling.md) from its setup file: the generic model and
// marker set, scaled by manual factors and marker-pair measurements, then its markers placed on
// the static trial. The tool itself is msk::RunScaleTool.

#include "cli/tool.hpp"
#include "msk/tool/scale_tool.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-scale", "Scale a generic model to a participant (OpenSim's ScaleTool: model scaler and marker placer)");
  msk::ScaleToolSettings s;
  auto& app = tool.app();
  app.add_option("--setup", s.setup_file, "OpenSim ScaleTool setup (.xml)")->required();
  tool.AddOutput(s.output_model, "The final model (.osim): after marker placement when the setup applies it, else the scaled model", false);
  app.add_option("--scaled-model", s.scaled_model, "The scaled model before marker placement (.osim; overrides the setup's)");
  app.add_option("--results-dir", s.results_dir, "Write the outputs the setup names into this folder instead of beside the setup");
  app.add_flag("--marker-placement-only", s.marker_placement_only, "Skip the model scaler: place the markers on the generic model as it is");
  return tool.Run(argc, argv, [&]() { return tool.Finish(msk::RunScaleTool(s, tool.callbacks())); });
}
