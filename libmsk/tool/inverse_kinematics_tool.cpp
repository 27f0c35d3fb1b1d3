#include "msk/tool/inverse_kinematics_tool.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include "msk/core/error.hpp"
#include "msk/core/frame_range.hpp"
#include "msk/ik/marker_ik.hpp"
#include "msk/ik/marker_ik_run.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/ik_setup_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/trc_file.hpp"
#include "msk/tool/coordinate_references.hpp"

namespace msk {
namespace {

std::string ErrorsPath(const std::string& output) {
  std::filesystem::path p(output);
  return (p.parent_path() / (p.stem().string() + "_ik_marker_errors.sto")).string();
}

}  // namespace

ToolRun RunInverseKinematicsTool(InverseKinematicsToolSettings in, const ToolCallbacks& cb) {
  IkSetup setup;
  if (!in.setup_file.empty()) {
    setup = ReadIkSetup(in.setup_file);
    if (in.model_file.empty()) in.model_file = setup.model_file;
    if (in.marker_file.empty()) in.marker_file = setup.marker_file;
    if (in.output_file.empty()) in.output_file = setup.output_motion_file;
    if (in.coordinate_file.empty()) in.coordinate_file = setup.coordinate_file;
    if (!in.time_range && setup.has_time_range) in.time_range = std::vector<double>{setup.time_start, setup.time_end};
  }
  if (in.model_file.empty()) throw std::invalid_argument("no model: give --model or a setup file with <model_file>");
  if (in.marker_file.empty()) throw std::invalid_argument("no markers: give --markers or a setup file with <marker_file>");
  if (in.output_file.empty()) throw std::invalid_argument("no output: give --output or a setup file with <output_motion_file>");
  if (in.errors_file.empty()) in.errors_file = ErrorsPath(in.output_file);
  RefuseOverwrite(in.output_file, {in.model_file, in.marker_file, in.setup_file});
  RefuseOverwrite(in.errors_file, {in.model_file, in.marker_file, in.setup_file, in.output_file});

  const Model model = ReadOsim(in.model_file);
  MarkerTable trc = ReadTrc(in.marker_file);
  trc.ConvertUnits(LengthUnit::kMetre);

  // Marker weights as OpenSim's IK tool gives them: an applied task's weight, none for a task
  // that does not apply, the reference's default weight 1 for a marker no task names; then
  // --weights (0 leaves a marker out). On Rajagopal's walk OpenSim's marker errors cover exactly
  // the 39 applied markers, not the 2 whose tasks do not apply.
  std::map<std::string, double> weight;
  std::vector<IkCoordinateTask> coordinate_tasks;
  std::vector<int> from_file;         // coordinates whose tasks follow the coordinate file,
  std::vector<size_t> from_file_task;  // and where those tasks are in coordinate_tasks
  for (const auto& t : setup.tasks) {
    if (!t.is_coordinate) {
      if (model.FindMarker(t.name) < 0) {  // OpenSim tracks only the markers the model has
        if (t.apply) cb.Warn(in.setup_file + ": IK task marker '" + t.name + "' is not on the model: not tracked");
        continue;
      }
      weight[t.name] = t.apply ? t.weight : 0.0;
      continue;
    }
    const int c = model.FindCoordinate(t.name);
    if (c < 0) throw ParseError(in.setup_file, "IK task names coordinate '" + t.name + "', which the model does not have");
    if (!t.apply || t.weight <= 0) continue;
    if (t.value_type == "from_file") {
      if (in.coordinate_file.empty())
        throw ParseError(in.setup_file, "coordinate task '" + t.name + "': value_type from_file, but the setup names no <coordinate_file>");
      from_file.push_back(c);
      from_file_task.push_back(coordinate_tasks.size());
    }
    double value = model.coordinates[c].default_value;
    if (t.value_type == "manual_value") value = IsStoredInDegrees(model, c) ? t.value * M_PI / 180 : t.value;
    coordinate_tasks.push_back({c, t.weight, value});
  }
  for (const auto& m : model.markers) weight.emplace(m.name, 1.0);
  for (const auto& [name, w] : ParseNameValues(in.weights, "--weights")) {
    if (model.FindMarker(name) < 0) throw std::invalid_argument("--weights: the model has no marker '" + name + "'");
    if (w < 0) throw std::invalid_argument("--weights: weight of '" + name + "' must not be negative");
    weight[name] = w;
  }
  std::vector<IkMarkerTask> tasks;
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
    throw ParseError(in.marker_file, "none of the model's weighted markers is in the marker file (model markers: " + unmatched + ")");

  // Locked coordinates: held at the given value (degrees for rotational coordinates).
  IkOptions options;
  options.max_iterations = in.max_iterations;
  Eigen::VectorXd q = model.DefaultCoordinates();
  for (const auto& [name, v] : ParseNameValues(in.lock, "--lock")) {
    const int c = model.FindCoordinate(name);
    if (c < 0) throw std::invalid_argument("--lock: the model has no coordinate '" + name + "'");
    q[c] = IsStoredInDegrees(model, c) ? v * M_PI / 180 : v;
    options.locked.push_back(c);
  }
  ApplyCouplers(model, q);

  // Frames inside the time range (OpenSim's IK tool runs those whose time lies in it).
  const FrameRange range = SelectTimeRange(trc.time, in.time_range.value_or(std::vector<double>{}), in.marker_file, FrameRule::kInside);
  const int first = range.first, frames = range.size();

  MarkerIk ik(model, tasks, coordinate_tasks, options);
  Eigen::VectorXd time = trc.time.segment(first, frames);
  // from_file tasks: the coordinate file's spline at each frame's time (tool/coordinate_references.hpp).
  Eigen::MatrixXd file_values;
  if (!from_file.empty()) file_values = CoordinateFileValues(model, in.coordinate_file, from_file, std::vector<double>(time.data(), time.data() + time.size()));
  ToolRun s;
  const auto start = std::chrono::steady_clock::now();
  IkRunOptions run;
  run.search_first_frame = true;  // the first frame has only the default pose to start from
  run.on_frame = [&](int f, const IkFrameResult&, const Eigen::VectorXd&) { cb.Progress(f + 1, frames); };
  const IkTrajectory sol = RunMarkerIk(
      ik, frames, q, static_cast<int>(model.markers.size()),
      [&](int f, Eigen::Matrix3Xd& targets) {
        for (size_t k = 0; k < from_file.size(); ++k) ik.SetCoordinateValue(from_file_task[k], file_values(static_cast<Eigen::Index>(k), f));
        targets.setConstant(std::numeric_limits<double>::quiet_NaN());
        for (size_t m = 0; m < model.markers.size(); ++m)
          if (trc_column[m] >= 0) targets.col(static_cast<Eigen::Index>(m)) = trc.position(first + f, trc_column[m]);
      },
      run);
  const Eigen::MatrixXd& Q = sol.q;
  s.failed = sol.failed;
  s.frames = frames;
  s.ms_per_frame = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;

  Table motion = TableFromCoordinates(model, time, Q, true);
  motion.name = "Coordinates";
  motion.comments = {"Units are S.I. units (second, meters, Newtons, ...)", "Angles are in degrees.",
                     "Written by msk-ik from " + in.marker_file};
  Table err;
  err.name = "Model Marker Errors from IK";
  err.labels = IkErrorLabels();
  err.time = time;
  err.values = sol.errors;
  err.comments.push_back("worst_marker: index of the marker with the largest error; status: 0 ok, 1 iteration limit, 4 no markers");
  for (size_t m = 0; m < model.markers.size(); ++m) err.comments.push_back("marker " + std::to_string(m) + " = " + model.markers[m].name);
  std::string outputs = in.output_file + " and " + in.errors_file;
  if (!unmatched.empty()) outputs += " (model markers not in the marker file, skipped: " + unmatched + ")";
  s.outputs.push_back({in.output_file, std::move(motion)});
  s.outputs.push_back({in.errors_file, std::move(err)});
  char line[1024];
  std::snprintf(line, sizeof line, "%d frames, %.3f ms per frame, marker error RMS <= %.4f mm, max %.4f mm; wrote %s", s.frames,
                s.ms_per_frame, 1e3 * sol.worst_rms, 1e3 * sol.worst_max, outputs.c_str());
  s.summary = line;
  s.failure = std::to_string(s.failed) + " of " + std::to_string(s.frames) + " frames did not converge";
  s.failure_listed = "see the status column of the errors file";
  return s;
}

}  // namespace msk
