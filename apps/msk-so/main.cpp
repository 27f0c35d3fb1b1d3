// msk-so: static optimisation (docs/requirements.md §6, thesis eq 5.5) with OpenSim's file formats: muscle
// activations and forces per frame from a motion and external loads, optionally with some
// activations held (the grip-strength override). The tool itself is msk::RunStaticOptimizationTool.

#include "cli/tool.hpp"
#include "msk/tool/static_optimization_tool.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-so", "Static optimisation: muscle activations that balance inverse dynamics at least sum of a^p");
  msk::StaticOptimizationToolSettings s;
  bool strict = false;
  tool.AddModel(s.model_file, false);
  tool.AddCoordinates(s.coordinates_file, false);
  tool.AddOutput(s.output_folder, "Output folder (<model>_StaticOptimization_{activation,force,status}.sto)", false);
  tool.AddExternalLoads(s.external_loads_file);
  auto& app = tool.app();
  app.add_option("--objective", s.objective,
                 "torque (default): the thesis' formulation (R F(a) = tau, small torques skipped); opensim: OpenSim's StaticOptimization "
                 "(rigid-tendon optimal force, no passive force, every independent coordinate, activations >= 0.01)")
      ->check(CLI::IsMember({"torque", "opensim"}));
  app.add_option("--force-model", s.force_model,
                 "flv (default): force-length-velocity with a rigid tendon (OpenSim's use_muscle_physiology); ideal: F = a F0")
      ->check(CLI::IsMember({"ideal", "flv"}));
  app.add_option("--exponent", s.exponent, "Activation exponent p of the cost sum a^p (default 2)")->check(CLI::Range(1.0, 10.0));
  app.add_option("--reserves", s.reserves, "Reserve actuators: coordinate=optimal_force,...")->delimiter(',');
  app.add_option("--force-set", s.force_set_files,
                 "OpenSim ForceSet file(s) whose actuators join the model's (reserves and residuals, as AnalyzeTool's force_set_files)")
      ->check(CLI::ExistingFile);
  app.add_option("--every", s.every, "Solve every K-th frame (default 1)")->check(CLI::PositiveNumber);
  app.add_option("--skip-below", s.skip_below, "Torque objective: leave coordinates with |tau| below this unconstrained, N m")->capture_default_str();
  app.add_option("--fix-activations", s.fixed_activations_file, "Activations to hold (.sto: time + muscle columns, e.g. from msk-emg apply-grip)");
  app.add_option("--lowpass", s.lowpass_cutoff, "Low-pass cutoff for the coordinates, Hz (negative: none; OpenSim's IIR + padding)");
  app.add_option("--time-range", s.time_range, "First and last time, s")->expected(2);
  app.add_flag("--strict", strict, "Write nothing if any frame cannot be solved (exit 1 either way)");
  app.add_option("--setup", s.setup_file,
                 "OpenSim AnalyzeTool setup with a StaticOptimization (.xml): model, coordinates, external loads, filter, time range, "
                 "exponent, use_muscle_physiology, step_interval; it implies --objective opensim; flags override it");
  app.add_flag("!--no-limit-forces", s.coordinate_limit_forces, "Leave out the model's CoordinateLimitForces");
  return tool.Run(argc, argv, [&]() { return tool.Finish(msk::RunStaticOptimizationTool(s, tool.callbacks()), strict); });
}
