// msk-so: static optimisation (docs/requirements.md §6, thesis eq 5.5) with OpenSim's file formats: muscle
// activations and forces per frame from a motion and external loads, optionally with some
// activations held (the grip-strength override).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/motion_inputs.hpp"
#include "cli/progress.hpp"
#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "msk/core/frame_range.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/inverse_dynamics_run.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/so_setup_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/so/held_activations.hpp"
#include "msk/so/static_optimization.hpp"
#include "msk/so/static_optimization_run.hpp"

namespace {

// "coord=force,coord=force" → reserves on independent coordinates.
std::vector<msk::ReserveActuator> ParseReserves(const msk::Model& model, const std::vector<std::string>& items) {
  std::vector<msk::ReserveActuator> out;
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--reserves: '" + item + "' is not coordinate=optimal_force");
    msk::ReserveActuator r;
    r.coordinate = model.FindCoordinate(item.substr(0, eq));
    if (r.coordinate < 0) throw std::invalid_argument("--reserves: the model has no coordinate '" + item.substr(0, eq) + "'");
    try {
      r.optimal_force = std::stod(item.substr(eq + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--reserves: '" + item.substr(eq + 1) + "' is not a number");
    }
    out.push_back(r);
  }
  return out;
}

// Activations to hold, by actuator, at time t (linear interpolation; the table must cover t).

}  // namespace

int main(int argc, char** argv) {
  cli::Tool tool("msk-so", "Static optimisation: muscle activations that balance inverse dynamics at least sum of a^p");
  std::string model_path, coords_path, output, loads_path, fixed_path, objective = "torque", force_model = "flv", setup_path;
  double lowpass = -1, exponent = 2, skip_below = 0.1;
  int every = 1;
  std::vector<std::string> reserves, force_sets;
  std::vector<double> time_range;
  bool strict = false, with_limits = true, replace_force_set = false;
  tool.AddModel(model_path, false);
  tool.AddCoordinates(coords_path, false);
  tool.AddOutput(output, "Output folder (<model>_StaticOptimization_{activation,force,status}.sto)", false);
  tool.AddExternalLoads(loads_path);
  auto& app = tool.app();
  app.add_option("--objective", objective,
                 "torque: the thesis' formulation (R F(a) = tau, small torques skipped); opensim: OpenSim's StaticOptimization "
                 "(rigid-tendon optimal force, no passive force, every independent coordinate, activations >= 0.01)")
      ->check(CLI::IsMember({"torque", "opensim"}))
      ->capture_default_str();
  app.add_option("--force-model", force_model, "ideal: F = a F0; flv: force-length-velocity with a rigid tendon (OpenSim's use_muscle_physiology)")
      ->check(CLI::IsMember({"ideal", "flv"}))
      ->capture_default_str();
  app.add_option("--exponent", exponent, "Activation exponent p of the cost sum a^p")->check(CLI::Range(1.0, 10.0))->capture_default_str();
  app.add_option("--reserves", reserves, "Reserve actuators: coordinate=optimal_force,...")->delimiter(',');
  app.add_option("--force-set", force_sets,
                 "OpenSim ForceSet file(s) whose actuators join the model's (reserves and residuals, as AnalyzeTool's force_set_files)")
      ->check(CLI::ExistingFile);
  app.add_option("--every", every, "Solve every K-th frame")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--skip-below", skip_below, "Torque objective: leave coordinates with |tau| below this unconstrained, N m")->capture_default_str();
  app.add_option("--fix-activations", fixed_path, "Activations to hold (.sto: time + muscle columns, e.g. from msk-emg apply-grip)");
  app.add_option("--lowpass", lowpass, "Low-pass cutoff for the coordinates, Hz (negative: none; OpenSim's IIR + padding)");
  app.add_option("--time-range", time_range, "First and last time, s")->expected(2);
  app.add_flag("--strict", strict, "Write nothing if any frame cannot be solved (exit 1 either way)");
  app.add_option("--setup", setup_path,
                 "OpenSim AnalyzeTool setup with a StaticOptimization (.xml): model, coordinates, external loads, filter, time range, "
                 "exponent, use_muscle_physiology, step_interval; it implies --objective opensim; flags override it");
  app.add_flag("!--no-limit-forces", with_limits, "Leave out the model's CoordinateLimitForces");
  return tool.Run(argc, argv, [&]() -> int {
    std::string prefix;  // OpenSim names the outputs after its AnalyzeTool; without a setup, the model
    if (!setup_path.empty()) {
      const msk::SoSetup st = msk::ReadSoSetup(setup_path);
      prefix = st.name;
      if (model_path.empty()) model_path = st.model_file;
      if (coords_path.empty()) coords_path = st.coordinates_file;
      if (loads_path.empty()) loads_path = st.external_loads_file;
      if (output.empty()) output = st.results_directory.empty() ? std::filesystem::path(setup_path).parent_path().string() : st.results_directory;
      if (app.count("--objective") == 0) objective = "opensim";
      if (app.count("--force-model") == 0) force_model = st.use_muscle_physiology ? "flv" : "ideal";
      if (app.count("--exponent") == 0) exponent = st.activation_exponent;
      if (app.count("--lowpass") == 0) lowpass = st.lowpass_cutoff;
      if (app.count("--every") == 0) every = st.step_interval;
      if (time_range.empty() && st.has_time_range) time_range = {st.initial_time, st.final_time};
      if (force_sets.empty()) force_sets = st.force_set_files;
      replace_force_set = st.replace_force_set;
    }
    if (model_path.empty() || coords_path.empty() || output.empty())
      throw std::invalid_argument("give --model, --coordinates and --output (or a setup file that names them)");
    msk::Model model = msk::ReadOsim(model_path);
    if (replace_force_set && force_sets.empty())
      throw std::invalid_argument("the setup replaces the model's force set (replace_force_set true) but names no force_set_files");
    for (size_t k = 0; k < force_sets.size(); ++k) msk::AppendForceSet(model, force_sets[k], replace_force_set && k == 0);
    for (const std::string& line : msk::ForcesNotApplied(model, {}, true)) tool.Warn(line);
    // OpenSim's StaticOptimization (inside its AnalyzeTool) differentiates a spline of the speeds.
    const cli::MotionInputs in = cli::ReadMotionInputs(
        model, coords_path, lowpass, loads_path, objective == "opensim" ? msk::AccelerationSource::kSpeedSpline : msk::AccelerationSource::kCoordinateSpline);
    const msk::SmoothedCoordinates& sm = in.smoothed;
    const msk::ExternalLoadSet& loads = in.loads;
    msk::StaticOptimizationOptions options;
    options.objective = objective == "opensim" ? msk::SoObjective::kOpenSim : msk::SoObjective::kTorque;
    options.force_model = force_model == "ideal" ? msk::SoForceModel::kIdeal : msk::SoForceModel::kForceLengthVelocity;
    options.exponent = exponent;
    options.skip_below = skip_below;
    options.reserves = ParseReserves(model, reserves);
    msk::StaticOptimizer so(model, options);
    const msk::HeldActivations fixed =
        fixed_path.empty() ? msk::HeldActivations() : msk::HeldActivations(msk::ReadStorage(fixed_path), so.actuator_names(), fixed_path);

    const msk::FrameRange range = msk::SelectTimeRange(sm.t, time_range, coords_path, msk::FrameRule::kAnalysis);
    const std::vector<int> frames = msk::FrameIndices(range, every);
    const int nf = static_cast<int>(frames.size());
    msk::Table act, force, status;
    act.name = "Static Optimization";
    force.name = "Static Optimization Forces";
    status.name = "Static Optimization Status";
    act.labels = force.labels = so.actuator_names();
    status.labels = msk::SoStatusLabels();
    act.comments = {"Activations from msk-so (objective " + objective + ", force model " + force_model + ", exponent " + std::to_string(exponent) + ")."};
    force.comments = {"Muscle forces along the path (N) and reserve generalized forces, from msk-so."};
    status.comments = {"Per frame: converged (1/0), solver iterations, max |R F - tau| (N m), largest reserve generalized force, coordinates matched, 1 if Ipopt solved it."};
    msk::InverseDynamicsOptions id_options;
    id_options.coordinate_limit_forces = with_limits;
    msk::InverseDynamics id(model, id_options);
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::MatrixXd tau = msk::RunInverseDynamics(id, sm, loads, frames);  // the solved frames only
    cli::Progress progress(tool.show_progress(), "msk-so", nf);
    msk::SoRunOptions run;
    run.held = &fixed;
    run.on_frame = [&](int f, int k, const msk::SoFrameResult& r) {
      if (!r.converged) {
        char line[512];
        std::snprintf(line, sizeof line, "frame %d (t = %.6g s) not solved: %s; constraint residual %.3g N m", k + 1, sm.t[k],
                      r.message.empty() ? "no solution within the bounds" : r.message.c_str(), r.residual);
        tool.Warn(line);
      }
      progress.Update(f + 1);
    };
    const msk::SoTrajectory sol = msk::RunStaticOptimization(so, sm, tau, frames, run);
    const double solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const int failed = sol.failed;
    act.time = sol.time;
    act.values = sol.activation;
    force.values = sol.force;
    status.values = sol.status;
    progress.Finish();
    force.time = status.time = act.time;
    if (failed > 0 && strict) {
      return tool.FramesFailed(std::to_string(failed) + " of " + std::to_string(nf) + " frames not solved (--strict: nothing written)");
    }
    std::filesystem::create_directories(output);
    const std::string base = (std::filesystem::path(output) / ((prefix.empty() ? model.name : prefix) + "_StaticOptimization_")).string();
    msk::StagedOutputs out;
    out.Stage(base + "activation.sto", [&](std::ostream& o) { msk::WriteStorage(o, act); });
    out.Stage(base + "force.sto", [&](std::ostream& o) { msk::WriteStorage(o, force); });
    out.Stage(base + "status.sto", [&](std::ostream& o) { msk::WriteStorage(o, status); });
    out.Commit();
    char line[256];
    std::snprintf(line, sizeof line, "%d frames, %d solved, %.4f ms per frame (ID + moment arms + solve); wrote %s*.sto", nf, nf - failed,
                  solve_ms / std::max(nf, 1), base.c_str());
    tool.Info(line);
    // The contract of every tool: 1 when some frame failed (the outputs say which).
    if (failed > 0) return tool.FramesFailed(std::to_string(failed) + " of " + std::to_string(nf) + " frames not solved (see " + base + "status.sto)");
    return cli::kExitOk;
  });
}
