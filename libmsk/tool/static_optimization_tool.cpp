#include "msk/tool/static_optimization_tool.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "msk/core/frame_range.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/inverse_dynamics_run.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/so_setup_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/so/held_activations.hpp"
#include "msk/so/static_optimization.hpp"
#include "msk/so/static_optimization_run.hpp"
#include "msk/tool/motion_inputs.hpp"

namespace msk {
namespace {

// The setup's values where the settings leave them unset; returns the output prefix
// (OpenSim names the outputs after its AnalyzeTool) and whether the force set is replaced.
struct FromSetup {
  std::string prefix;
  bool replace_force_set = false;
};

FromSetup FillFromSetup(StaticOptimizationToolSettings& s) {
  FromSetup out;
  if (s.setup_file.empty()) return out;
  const SoSetup st = ReadSoSetup(s.setup_file);
  out.prefix = st.name;
  out.replace_force_set = st.replace_force_set;
  if (s.model_file.empty()) s.model_file = st.model_file;
  if (s.coordinates_file.empty()) s.coordinates_file = st.coordinates_file;
  if (s.external_loads_file.empty()) s.external_loads_file = st.external_loads_file;
  if (s.output_folder.empty())
    s.output_folder = st.results_directory.empty() ? std::filesystem::path(s.setup_file).parent_path().string() : st.results_directory;
  if (!s.objective) s.objective = "opensim";
  if (!s.force_model) s.force_model = st.use_muscle_physiology ? "flv" : "ideal";
  if (!s.exponent) s.exponent = st.activation_exponent;
  if (!s.lowpass_cutoff) s.lowpass_cutoff = st.lowpass_cutoff;
  if (!s.every) s.every = st.step_interval;
  if (!s.time_range && st.has_time_range) s.time_range = std::vector<double>{st.initial_time, st.final_time};
  if (!s.force_set_files || s.force_set_files->empty()) s.force_set_files = st.force_set_files;
  return out;
}

// "coord=force" items → reserves on independent coordinates.
std::vector<ReserveActuator> Reserves(const Model& model, const std::vector<std::string>& items) {
  std::vector<ReserveActuator> out;
  for (const auto& [name, force] : ParseNameValues(items, "--reserves")) {
    ReserveActuator r;
    r.coordinate = model.FindCoordinate(name);
    if (r.coordinate < 0) throw std::invalid_argument("--reserves: the model has no coordinate '" + name + "'");
    r.optimal_force = force;
    out.push_back(r);
  }
  return out;
}

}  // namespace

ToolRun RunStaticOptimizationTool(StaticOptimizationToolSettings s, const ToolCallbacks& cb) {
  const FromSetup setup = FillFromSetup(s);
  if (s.model_file.empty() || s.coordinates_file.empty() || s.output_folder.empty())
    throw std::invalid_argument("give --model, --coordinates and --output (or a setup file that names them)");
  const std::string objective = s.objective.value_or("torque"), force_model = s.force_model.value_or("flv");
  if (objective != "torque" && objective != "opensim") throw std::invalid_argument("objective '" + objective + "': use torque or opensim");
  if (force_model != "flv" && force_model != "ideal") throw std::invalid_argument("force model '" + force_model + "': use flv or ideal");
  const double exponent = s.exponent.value_or(2);
  const std::vector<std::string> force_sets = s.force_set_files.value_or(std::vector<std::string>{});
  Model model = ReadOsim(s.model_file);
  if (setup.replace_force_set && force_sets.empty())
    throw std::invalid_argument("the setup replaces the model's force set (replace_force_set true) but names no force_set_files");
  for (size_t k = 0; k < force_sets.size(); ++k) AppendForceSet(model, force_sets[k], setup.replace_force_set && k == 0);
  for (const std::string& line : ForcesNotApplied(model, {}, true)) cb.Warn(line);
  // OpenSim's StaticOptimization (inside its AnalyzeTool) differentiates a spline of the speeds.
  const MotionInputs in = ReadMotionInputs(model, s.coordinates_file, s.lowpass_cutoff.value_or(-1), s.external_loads_file,
                                           objective == "opensim" ? AccelerationSource::kSpeedSpline : AccelerationSource::kCoordinateSpline);
  const SmoothedCoordinates& sm = in.smoothed;
  StaticOptimizationOptions options;
  options.objective = objective == "opensim" ? SoObjective::kOpenSim : SoObjective::kTorque;
  options.force_model = force_model == "ideal" ? SoForceModel::kIdeal : SoForceModel::kForceLengthVelocity;
  options.exponent = exponent;
  options.skip_below = s.skip_below;
  options.reserves = Reserves(model, s.reserves);
  const Table fixed = s.fixed_activations_file.empty() ? Table() : ReadStorage(s.fixed_activations_file);

  const FrameRange range = SelectTimeRange(sm.t, s.time_range.value_or(std::vector<double>{}), s.coordinates_file, FrameRule::kAnalysis);
  const std::vector<int> frames = FrameIndices(range, s.every.value_or(1));
  ToolRun run;
  run.frames = static_cast<int>(frames.size());
  InverseDynamicsOptions id_options;
  id_options.coordinate_limit_forces = s.coordinate_limit_forces;
  const auto t0 = std::chrono::steady_clock::now();
  const auto on_frame = [&](int f, int k, const SoFrameResult& r) {
    if (!r.converged) {
      char line[512];
      std::snprintf(line, sizeof line, "frame %d (t = %.6g s) not solved: %s; constraint residual %.3g N m", k + 1, sm.t[k],
                    r.message.empty() ? "no solution within the bounds" : r.message.c_str(), r.residual);
      cb.Warn(line);
    }
    cb.Progress(f + 1, run.frames);
  };
  std::vector<std::string> actuators;
  SoTrajectory sol = RunMotionStaticOptimization(model, sm, in.loads, frames, options, id_options, s.fixed_activations_file.empty() ? nullptr : &fixed,
                                                 s.fixed_activations_file, on_frame, &actuators);
  const double solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  run.failed = sol.failed;
  run.ms_per_frame = solve_ms / std::max(run.frames, 1);

  Table act, force, status;
  act.name = "Static Optimization";
  force.name = "Static Optimization Forces";
  status.name = "Static Optimization Status";
  act.labels = force.labels = actuators;
  status.labels = SoStatusLabels();
  act.comments = {"Activations from msk-so (objective " + objective + ", force model " + force_model + ", exponent " + std::to_string(exponent) + ")."};
  force.comments = {"Muscle forces along the path (N) and reserve generalized forces, from msk-so."};
  status.comments = {"Per frame: converged (1/0), solver iterations, max |R F - tau| (N m), largest reserve generalized force, coordinates matched, 1 if Ipopt solved it."};
  act.time = force.time = status.time = sol.time;
  act.values = std::move(sol.activation);
  force.values = std::move(sol.force);
  status.values = std::move(sol.status);
  const std::string base =
      (std::filesystem::path(s.output_folder) / ((setup.prefix.empty() ? model.name : setup.prefix) + "_StaticOptimization_")).string();
  run.outputs.push_back({base + "activation.sto", std::move(act)});
  run.outputs.push_back({base + "force.sto", std::move(force)});
  run.outputs.push_back({base + "status.sto", std::move(status)});
  char line[256];
  std::snprintf(line, sizeof line, "%d frames, %d solved, %.4f ms per frame (ID + moment arms + solve); wrote %s*.sto", run.frames,
                run.frames - run.failed, run.ms_per_frame, base.c_str());
  run.summary = line;
  run.failure = std::to_string(run.failed) + " of " + std::to_string(run.frames) + " frames not solved";
  run.failure_listed = "see " + base + "status.sto";
  return run;
}

}  // namespace msk
