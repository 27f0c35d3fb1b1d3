#include "msk/tool/inverse_dynamics_tool.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "msk/core/frame_range.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/inverse_dynamics_run.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/id_setup_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/tool/motion_inputs.hpp"

namespace msk {
namespace {

void FillFromSetup(InverseDynamicsToolSettings& s) {
  if (s.setup_file.empty()) return;
  const IdSetup setup = ReadIdSetup(s.setup_file);
  if (s.model_file.empty()) s.model_file = setup.model_file;
  if (s.coordinates_file.empty()) s.coordinates_file = setup.coordinates_file;
  if (s.external_loads_file.empty()) s.external_loads_file = setup.external_loads_file;
  if (s.output_file.empty() && !setup.output_gen_force_file.empty()) {
    const std::filesystem::path folder =
        setup.results_directory.empty() ? std::filesystem::path(s.setup_file).parent_path() : std::filesystem::path(setup.results_directory);
    s.output_file = (folder / std::filesystem::path(setup.output_gen_force_file).filename()).string();
  }
  if (!s.lowpass_cutoff) s.lowpass_cutoff = setup.lowpass_cutoff;
  if (!s.time_range && setup.has_time_range) s.time_range = std::vector<double>{setup.time_start, setup.time_end};
  if (!s.forces_to_exclude) s.forces_to_exclude = setup.forces_to_exclude;
}

// OpenSim's forces_to_exclude: group names or the names of the model's forces. Without a list
// (no setup, no flag) muscles are left out, as the tool has always done; muscles never apply
// force here (no activations).
struct Exclusion {
  std::vector<std::string> named;
  bool muscles = true, all = false;
};

Exclusion ResolveExclusion(const Model& model, const std::vector<std::string>& list) {
  Exclusion x;
  x.muscles = list.empty();
  for (const std::string& f : list) {
    if (f == "All" || f == "all") {
      x.muscles = x.all = true;
    } else if (f == "Muscles" || f == "muscles") {
      x.muscles = true;
    } else if (f == "Actuators" || f == "actuators") {
      continue;  // no controls: they apply no force
    } else {
      bool known = model.FindMuscle(f) >= 0;
      for (const auto& o : model.other_forces) known = known || o.name == f;
      for (const auto& c : model.coordinate_limit_forces) known = known || c.name == f;
      for (const auto& a : model.actuators) known = known || a.name == f;
      if (!known) throw std::invalid_argument("forces to exclude: the model has no force or force group '" + f + "' (groups: Muscles, Actuators, All)");
      x.named.push_back(f);
    }
  }
  return x;
}

}  // namespace

ToolRun RunInverseDynamicsTool(InverseDynamicsToolSettings s, const ToolCallbacks& cb) {
  FillFromSetup(s);
  if (s.model_file.empty() || s.coordinates_file.empty() || s.output_file.empty())
    throw std::invalid_argument("give --model, --coordinates and --output (or a setup file that names them)");
  RefuseOverwrite(s.output_file, {s.model_file, s.coordinates_file, s.external_loads_file, s.setup_file});
  const Model model = ReadOsim(s.model_file);
  const Exclusion exclusion = ResolveExclusion(model, s.forces_to_exclude.value_or(std::vector<std::string>{}));
  if (!exclusion.all)
    for (const std::string& line : ForcesNotApplied(model, exclusion.named, exclusion.muscles)) cb.Warn(line);
  const double lowpass = s.lowpass_cutoff.value_or(-1);
  const MotionInputs in = ReadMotionInputs(model, s.coordinates_file, lowpass, s.external_loads_file);
  const FrameRange range = SelectTimeRange(in.smoothed.t, s.time_range.value_or(std::vector<double>{}), s.coordinates_file, FrameRule::kAnalysis);

  InverseDynamicsOptions options;
  options.coordinate_limit_forces = s.coordinate_limit_forces && !exclusion.all;
  options.excluded_forces = exclusion.named;
  options.exact_coupled_rotations = s.exact_coupled_rotations;
  InverseDynamics id(model, options);
  ToolRun run;
  run.frames = range.size();
  Table out;
  out.name = "Inverse Dynamics";
  for (int c = 0; c < model.num_coordinates(); ++c) out.labels.push_back(GeneralizedForceLabel(model, c));
  out.time = in.smoothed.t.segment(range.first, run.frames);
  const auto start = std::chrono::steady_clock::now();
  InverseDynamicsRunOptions options_run;
  options_run.progress = [&](int done) { cb.Progress(done, run.frames); };
  out.values = RunInverseDynamics(id, in.smoothed, in.loads, FrameIndices(range), options_run);
  run.ms_per_frame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / run.frames;
  run.outputs.push_back({s.output_file, std::move(out)});
  char line[256];
  std::snprintf(line, sizeof line, "%d frames, %.4f ms per frame%s; wrote %s", run.frames, run.ms_per_frame,
                lowpass > 0 ? (", coordinates low-passed at " + std::to_string(lowpass) + " Hz").c_str() : "", s.output_file.c_str());
  run.summary = line;
  return run;
}

}  // namespace msk
