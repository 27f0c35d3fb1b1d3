#include "ik_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "msk/core/frame_range.hpp"
#include "msk/ik/marker_ik.hpp"
#include "msk/ik/marker_ik_run.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/ik_setup_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"

namespace msk_ik {
namespace {

// "name=value" pairs.
std::vector<std::pair<std::string, double>> Pairs(const std::vector<std::string>& items, const char* flag) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument(std::string(flag) + " takes name=value, got '" + s + "'");
    try {
      out.emplace_back(s.substr(0, eq), std::stod(s.substr(eq + 1)));
    } catch (const std::exception&) {
      throw std::invalid_argument(std::string(flag) + ": '" + s.substr(eq + 1) + "' is not a number (in '" + s + "')");
    }
  }
  return out;
}

std::string ErrorsPath(const std::string& output) {
  std::filesystem::path p(output);
  return (p.parent_path() / (p.stem().string() + "_ik_marker_errors.sto")).string();
}

}  // namespace

Summary Run(Inputs in, bool show_progress) {
  msk::IkSetup setup;
  if (!in.setup.empty()) {
    setup = msk::ReadIkSetup(in.setup);
    if (in.model.empty()) in.model = setup.model_file;
    if (in.markers.empty()) in.markers = setup.marker_file;
    if (in.output.empty()) in.output = setup.output_motion_file;
    if (in.time_range.empty() && setup.has_time_range) in.time_range = {setup.time_start, setup.time_end};
  }
  if (in.model.empty()) throw std::invalid_argument("no model: give --model or a setup file with <model_file>");
  if (in.markers.empty()) throw std::invalid_argument("no markers: give --markers or a setup file with <marker_file>");
  if (in.output.empty()) throw std::invalid_argument("no output: give --output or a setup file with <output_motion_file>");
  if (in.errors.empty()) in.errors = ErrorsPath(in.output);
  cli::RefuseOverwrite(in.output, {in.model, in.markers, in.setup});
  cli::RefuseOverwrite(in.errors, {in.model, in.markers, in.setup, in.output});

  const msk::Model model = msk::ReadOsim(in.model);
  msk::MarkerTable trc = msk::ReadTrc(in.markers);
  trc.ConvertUnits(msk::LengthUnit::kMetre);

  // Marker weights: the setup's tasks (or every model marker at 1), then --weights.
  std::map<std::string, double> weight;
  std::vector<msk::IkCoordinateTask> coordinate_tasks;
  bool any_marker_task = false;
  for (const auto& t : setup.tasks) {
    if (!t.is_coordinate) {
      any_marker_task = true;
      if (model.FindMarker(t.name) < 0) throw msk::ParseError(in.setup, "IK task names marker '" + t.name + "', which the model does not have");
      weight[t.name] = t.apply ? t.weight : 0.0;
      continue;
    }
    const int c = model.FindCoordinate(t.name);
    if (c < 0) throw msk::ParseError(in.setup, "IK task names coordinate '" + t.name + "', which the model does not have");
    if (!t.apply || t.weight <= 0) continue;
    if (t.value_type == "from_file") throw msk::ParseError(in.setup, "coordinate task '" + t.name + "': value_type from_file is not supported; use manual_value");
    double value = model.coordinates[c].default_value;
    if (t.value_type == "manual_value") value = msk::IsStoredInDegrees(model, c) ? t.value * M_PI / 180 : t.value;
    coordinate_tasks.push_back({c, t.weight, value});
  }
  if (!any_marker_task)
    for (const auto& m : model.markers) weight[m.name] = 1.0;
  for (const auto& [name, w] : Pairs(in.weights, "--weights")) {
    if (model.FindMarker(name) < 0) throw std::invalid_argument("--weights: the model has no marker '" + name + "'");
    if (w < 0) throw std::invalid_argument("--weights: weight of '" + name + "' must not be negative");
    weight[name] = w;
  }
  std::vector<msk::IkMarkerTask> tasks;
  std::vector<int> trc_column(model.markers.size(), -1);
  std::string unmatched;
  for (const auto& [name, w] : weight) {
    if (w <= 0) continue;
    const int m = model.FindMarker(name), c = trc.FindMarker(name);
    if (c < 0) {
      unmatched += (unmatched.empty() ? "" : ", ") + name;
      continue;
    }
    trc_column[static_cast<size_t>(m)] = c;
    tasks.push_back({m, w});
  }
  if (tasks.empty())
    throw msk::ParseError(in.markers, "none of the model's weighted markers is in the marker file (model markers: " + unmatched + ")");

  // Locked coordinates: held at the given value (degrees for rotational coordinates).
  msk::IkOptions options;
  options.max_iterations = in.max_iterations;
  Eigen::VectorXd q = model.DefaultCoordinates();
  for (const auto& [name, v] : Pairs(in.lock, "--lock")) {
    const int c = model.FindCoordinate(name);
    if (c < 0) throw std::invalid_argument("--lock: the model has no coordinate '" + name + "'");
    q[c] = msk::IsStoredInDegrees(model, c) ? v * M_PI / 180 : v;
    options.locked.push_back(c);
  }
  msk::ApplyCouplers(model, q);

  // Frames inside the time range (OpenSim's IK tool runs those whose time lies in it).
  const msk::FrameRange range = msk::SelectTimeRange(trc.time, in.time_range, in.markers, msk::FrameRule::kInside);
  const int first = range.first, frames = range.size();

  msk::MarkerIk ik(model, tasks, coordinate_tasks, options);
  Eigen::VectorXd time = trc.time.segment(first, frames);
  Summary s;
  cli::Progress progress(show_progress, "msk-ik", frames);
  const auto start = std::chrono::steady_clock::now();
  msk::IkRunOptions run;
  run.on_frame = [&](int f, const msk::IkFrameResult&, const Eigen::VectorXd&) { progress.Update(f + 1); };
  const msk::IkTrajectory sol = msk::RunMarkerIk(
      ik, frames, q, static_cast<int>(model.markers.size()),
      [&](int f, Eigen::Matrix3Xd& targets) {
        targets.setConstant(std::numeric_limits<double>::quiet_NaN());
        for (size_t m = 0; m < model.markers.size(); ++m)
          if (trc_column[m] >= 0) targets.col(static_cast<Eigen::Index>(m)) = trc.position(first + f, trc_column[m]);
      },
      run);
  progress.Finish();
  const Eigen::MatrixXd& Q = sol.q;
  s.failed = sol.failed;
  s.worst_rms = sol.worst_rms;
  s.worst_max = sol.worst_max;
  s.frames = frames;
  s.ms_per_frame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;

  msk::Table motion = msk::TableFromCoordinates(model, time, Q, true);
  motion.name = "Coordinates";
  motion.comments = {"Units are S.I. units (second, meters, Newtons, ...)", "Angles are in degrees.",
                     "Written by msk-ik from " + in.markers};
  msk::Table err;
  err.name = "Model Marker Errors from IK";
  err.labels = msk::IkErrorLabels();
  err.time = time;
  err.values = sol.errors;
  err.comments.push_back("worst_marker: index of the marker with the largest error; status: 0 ok, 1 iteration limit, 4 no markers");
  for (size_t m = 0; m < model.markers.size(); ++m) err.comments.push_back("marker " + std::to_string(m) + " = " + model.markers[m].name);
  msk::StagedOutputs out;
  out.Stage(in.output, [&](std::ostream& o) { msk::WriteStorage(o, motion); });
  out.Stage(in.errors, [&](std::ostream& o) { msk::WriteStorage(o, err); });
  out.Commit();
  s.outputs = in.output + " and " + in.errors;
  if (!unmatched.empty()) s.outputs += " (model markers not in the marker file, skipped: " + unmatched + ")";
  return s;
}

}  // namespace msk_ik
