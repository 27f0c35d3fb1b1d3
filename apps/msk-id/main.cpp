// msk-id: inverse dynamics (docs/requirements.md §5) with OpenSim's file formats: generalized forces for every
// coordinate from a motion and external loads.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/motion_inputs.hpp"
#include "cli/progress.hpp"
#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "msk/core/frame_range.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/inverse_dynamics_run.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/id_setup_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("msk-id", "Inverse dynamics: generalized forces from coordinates and external loads");
  std::string model_path, coords_path, output, loads_path, setup_path;
  double lowpass = -1;
  std::vector<double> time_range;
  std::vector<std::string> exclude;
  bool with_limits = true;
  tool.AddModel(model_path, false);
  tool.AddCoordinates(coords_path, false);
  tool.AddOutput(output, "Generalized forces (.sto, <coord>_moment / <coord>_force)", false);
  tool.AddExternalLoads(loads_path);
  auto& app = tool.app();
  app.add_option("--setup", setup_path, "OpenSim ID setup (.xml); flags override it");
  app.add_option("--lowpass", lowpass, "Low-pass cutoff for the coordinates, Hz (negative: none; OpenSim's IIR + padding)");
  app.add_option("--time-range", time_range, "First and last time, s")->expected(2);
  app.add_flag("!--no-limit-forces", with_limits, "Leave out the model's CoordinateLimitForces");
  app.add_option("--exclude-forces", exclude,
                 "Forces to leave out, by name or group (Muscles, Actuators, All), as OpenSim's forces_to_exclude; "
                 "muscles are never applied here")
      ->delimiter(',');
  return tool.Run(argc, argv, [&]() {
    bool lowpass_given = app.count("--lowpass") > 0;
    if (!setup_path.empty()) {
      const msk::IdSetup s = msk::ReadIdSetup(setup_path);
      if (model_path.empty()) model_path = s.model_file;
      if (coords_path.empty()) coords_path = s.coordinates_file;
      if (loads_path.empty()) loads_path = s.external_loads_file;
      if (output.empty() && !s.output_gen_force_file.empty())
        output = (std::filesystem::path(s.results_directory.empty() ? std::filesystem::path(setup_path).parent_path().string() : s.results_directory) /
                  std::filesystem::path(s.output_gen_force_file).filename())
                     .string();
      if (!lowpass_given) lowpass = s.lowpass_cutoff;
      if (time_range.empty() && s.has_time_range) time_range = {s.time_start, s.time_end};
      if (exclude.empty()) exclude = s.forces_to_exclude;
    }
    if (model_path.empty() || coords_path.empty() || output.empty())
      throw std::invalid_argument("give --model, --coordinates and --output (or a setup file that names them)");
    cli::RefuseOverwrite(output, {model_path, coords_path, loads_path, setup_path});
    const msk::Model model = msk::ReadOsim(model_path);
    // OpenSim's forces_to_exclude: group names or the names of the model's forces. Without a
    // list (no setup, no flag) muscles are left out, as the tool has always done.
    bool muscles_excluded = exclude.empty(), all_excluded = false;
    std::vector<std::string> named;
    for (const std::string& f : exclude) {
      if (f == "All" || f == "all") with_limits = false, muscles_excluded = all_excluded = true;
      else if (f == "Muscles" || f == "muscles") muscles_excluded = true;
      else if (f == "Actuators" || f == "actuators") continue;  // no controls: they apply no force
      else if (model.FindMuscle(f) >= 0) named.push_back(f);
      else {
        bool known = false;
        for (const auto& o : model.other_forces) known = known || o.name == f;
        for (const auto& a : model.actuators) known = known || a.name == f;
        if (!known) throw std::invalid_argument("forces to exclude: the model has no force or force group '" + f + "' (groups: Muscles, Actuators, All)");
        named.push_back(f);
      }
    }
    if (!all_excluded)
      for (const std::string& line : msk::ForcesNotApplied(model, named, muscles_excluded)) tool.Warn(line);
    const cli::MotionInputs in = cli::ReadMotionInputs(model, coords_path, lowpass, loads_path);
    const msk::SmoothedCoordinates& sm = in.smoothed;
    const msk::ExternalLoadSet& loads = in.loads;
    const msk::FrameRange range = msk::SelectTimeRange(sm.t, time_range, coords_path, msk::FrameRule::kAnalysis);
    const int first = range.first, last = range.last;
    const int frames = last - first + 1;
    msk::InverseDynamicsOptions options;
    options.coordinate_limit_forces = with_limits;
    options.excluded_forces = named;
    msk::InverseDynamics id(model, options);
    msk::Table out;
    out.name = "Inverse Dynamics";
    for (int c = 0; c < model.num_coordinates(); ++c) out.labels.push_back(msk::GeneralizedForceLabel(model, c));
    out.time = sm.t.segment(first, frames);
    out.values.resize(frames, model.num_coordinates());
    cli::Progress progress(tool.show_progress(), "msk-id", frames);
    const auto start = std::chrono::steady_clock::now();
    msk::InverseDynamicsRunOptions run;
    run.progress = [&](int done) { progress.Update(done); };
    out.values = msk::RunInverseDynamics(id, sm, loads, msk::FrameIndices(range), run);
    progress.Finish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
    msk::WriteStorage(output, out);
    char line[256];
    std::snprintf(line, sizeof line, "%d frames, %.4f ms per frame%s; wrote %s", frames, ms,
                  lowpass > 0 ? (", coordinates low-passed at " + std::to_string(lowpass) + " Hz").c_str() : "", output.c_str());
    tool.Info(line);
    return cli::kExitOk;
  });
}
