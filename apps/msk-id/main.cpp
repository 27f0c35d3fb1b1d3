// msk-id: inverse dynamics (docs/requirements.md §5) with OpenSim's file formats: generalized forces for every
// coordinate from a motion and external loads. The tool itself is msk::RunInverseDynamicsTool.

#include "cli/tool.hpp"
#include "msk/tool/inverse_dynamics_tool.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-id", "Inverse dynamics: generalized forces from coordinates and external loads");
  msk::InverseDynamicsToolSettings s;
  tool.AddModel(s.model_file, false);
  tool.AddCoordinates(s.coordinates_file, false);
  tool.AddOutput(s.output_file, "Generalized forces (.sto, <coord>_moment / <coord>_force)", false);
  tool.AddExternalLoads(s.external_loads_file);
  auto& app = tool.app();
  app.add_option("--setup", s.setup_file, "OpenSim ID setup (.xml); flags override it");
  app.add_option("--lowpass", s.lowpass_cutoff, "Low-pass cutoff for the coordinates, Hz (negative: none; OpenSim's IIR + padding)");
  app.add_option("--time-range", s.time_range, "First and last time, s")->expected(2);
  app.add_flag("!--no-limit-forces", s.coordinate_limit_forces, "Leave out the model's CoordinateLimitForces");
  app.add_flag("--exact-coupled-rotations", s.exact_coupled_rotations,
               "Exact velocity terms where one coordinate drives several rotations of a joint (Rajagopal 2016's knees) instead of "
               "OpenSim 4.6's; docs/inverse_dynamics.md");
  app.add_option("--exclude-forces", s.forces_to_exclude,
                 "Forces to leave out, by name or group (Muscles, Actuators, All), as OpenSim's forces_to_exclude; "
                 "muscles are never applied here")
      ->delimiter(',');
  return tool.Run(argc, argv, [&]() { return tool.Finish(msk::RunInverseDynamicsTool(s, tool.callbacks())); });
}
