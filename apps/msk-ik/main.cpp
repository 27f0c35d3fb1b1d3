// msk-ik: marker-based inverse kinematics (docs/requirements.md §4) with OpenSim's file formats. The
// tool itself is msk::RunInverseKinematicsTool.

#include "cli/tool.hpp"
#include "msk/tool/inverse_kinematics_tool.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-ik", "Inverse kinematics: joint angles from marker trajectories, frame by frame");
  msk::InverseKinematicsToolSettings s;
  tool.AddModel(s.model_file, false);
  tool.AddMarkers(s.marker_file, false);
  tool.AddOutput(s.output_file, "Coordinates (.mot, degrees, OpenSim layout)", false);
  tool.AddCoordinates(s.coordinate_file, false)->description("Coordinates the setup's from_file coordinate tasks follow (.mot/.sto; default: its <coordinate_file>)");
  auto& app = tool.app();
  app.add_option("--setup", s.setup_file, "OpenSim IK setup (.xml): model, markers, tasks, time range; flags override it");
  app.add_option("--weights", s.weights, "Marker weights name=w (0 leaves a marker out)")->delimiter(',');
  app.add_option("--time-range", s.time_range, "First and last time, s")->expected(2);
  app.add_option("--lock", s.lock, "Hold coordinates at a value: name=value (degrees for rotational coordinates)")->delimiter(',');
  app.add_option("--errors", s.errors_file, "Marker errors per frame (.sto; default <output>_ik_marker_errors.sto)");
  app.add_option("--max-iterations", s.max_iterations, "Levenberg-Marquardt iterations per frame")->capture_default_str();
  return tool.Run(argc, argv, [&]() { return tool.Finish(msk::RunInverseKinematicsTool(s, tool.callbacks())); });
}
