#include "msk/tool/scale_tool.hpp"

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "msk/core/error.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/scale_setup_file.hpp"
#include "msk/io/trc_file.hpp"
#include "msk/scale/marker_placement.hpp"
#include "msk/scale/measurement.hpp"
#include "msk/tool/coordinate_references.hpp"

namespace msk {
namespace {

// The trial in metres; `metres_per_unit` gets the file's unit (max_marker_movement is in it).
MarkerSamples SamplesOf(const std::string& path, double* metres_per_unit = nullptr) {
  MarkerTable trc = ReadTrc(path);
  if (metres_per_unit) *metres_per_unit = MetresPer(trc.units);
  trc.ConvertUnits(LengthUnit::kMetre);
  return {trc.marker_names, trc.time, trc.positions};
}

// ModelScaler::processModel: a factor of 1 for ground and every body, then the scaling_order's
// steps in turn.
std::vector<BodyScale> ScaleFactors(const Model& model, const ScaleSetup& setup, const std::string& setup_file, const ToolCallbacks& cb) {
  std::vector<BodyScale> scales;
  for (const Body& b : model.bodies) scales.push_back({b.name, Eigen::Vector3d::Ones()});
  for (const std::string& step : setup.scaling_order) {
    if (step == "manualScale") {
      for (const BodyScale& m : setup.manual_scales) {
        bool found = false;
        for (BodyScale& s : scales)
          if (s.segment == m.segment) s.factors = m.factors, found = true;
        if (!found) cb.Warn("manual scale of '" + m.segment + "' ignored: the model has no such body");
      }
      continue;
    }
    bool any = false;
    for (const Measurement& m : setup.measurements) any = any || m.apply;
    if (!any) continue;
    if (setup.scale_marker_file.empty()) throw ParseError(setup_file, "the ModelScaler applies measurements but names no <marker_file>");
    if (!setup.has_scale_time_range) throw ParseError(setup_file, "the ModelScaler applies measurements but gives no <time_range>");
    const MarkerSamples trial = SamplesOf(setup.scale_marker_file);
    if (trial.time.size() == 0) throw ParseError(setup.scale_marker_file, "the marker file has no frames");
    const auto [first, last] = MarkerFrameRange(trial.time, setup.scale_start, setup.scale_end);
    for (const Measurement& m : setup.measurements) {
      if (!m.apply) continue;
      std::string why;
      const double factor = MeasurementScaleFactor(model, trial, first, last, m, &why);
      if (std::isnan(factor)) cb.Warn("measurement '" + m.name + "' not used: " + why);
      else ApplyMeasurement(m, factor, scales);
    }
  }
  return scales;
}

// The static pose as OpenSim's MarkerPlacer writes it: a states table of one row, every
// coordinate's value (rad or m) and speed (0) under its path.
Table StaticPoseTable(const Model& model, double time, const Eigen::VectorXd& q) {
  Table t;
  t.name = "static pose";
  t.in_degrees = false;
  t.time = Eigen::VectorXd::Constant(1, time);
  t.values.resize(1, 2 * model.num_coordinates());
  for (int i = 0; i < model.num_coordinates(); ++i) {
    const Coordinate& c = model.coordinates[static_cast<size_t>(i)];
    const std::string path = "/jointset/" + model.joints[static_cast<size_t>(c.joint)].name + "/" + c.name;
    t.labels.push_back(path + "/value");
    t.labels.push_back(path + "/speed");
    t.values(0, 2 * i) = q[i];
    t.values(0, 2 * i + 1) = 0;
  }
  return t;
}

MarkerPlacement Place(const Model& model, const ScaleSetup& setup, const std::string& setup_file, const ToolCallbacks& cb) {
  if (setup.place_marker_file.empty()) throw ParseError(setup_file, "the MarkerPlacer applies but names no <marker_file>");
  if (!setup.has_place_time_range) throw ParseError(setup_file, "the MarkerPlacer applies but gives no <time_range>");
  std::vector<PlacementMarkerTask> markers;
  std::vector<PlacementCoordinateTask> coordinates;
  std::vector<int> from_file;          // coordinates whose tasks take the coordinate file's value,
  std::vector<size_t> from_file_task;  // and where those tasks are in `coordinates`
  for (const IkSetupTask& t : setup.tasks) {
    if (!t.is_coordinate) {
      if (model.FindMarker(t.name) < 0) {
        if (t.apply) cb.Warn("marker task '" + t.name + "' ignored: the model has no such marker");
        continue;
      }
      markers.push_back({t.name, t.apply ? t.weight : 0.0});  // not applied: not tracked
      continue;
    }
    if (!t.apply) continue;
    const int c = model.FindCoordinate(t.name);
    if (c < 0) throw ParseError(setup_file, "coordinate task '" + t.name + "': the model has no such coordinate");
    if (t.value_type == "from_file") {
      if (setup.coordinate_file.empty())
        throw ParseError(setup_file, "coordinate task '" + t.name + "': value_type from_file, but the MarkerPlacer names no <coordinate_file>");
      from_file.push_back(c);
      from_file_task.push_back(coordinates.size());
      coordinates.push_back({t.name, t.weight, true, 0.0});  // its value from the file, below
      continue;
    }
    const bool manual = t.value_type == "manual_value";
    coordinates.push_back({t.name, t.weight, manual, manual && IsStoredInDegrees(model, c) ? t.value * M_PI / 180 : t.value});
  }
  MarkerPlacementOptions options;
  options.start = setup.place_start;
  options.end = setup.place_end;
  double metres = 1;
  const MarkerSamples trial = SamplesOf(setup.place_marker_file, &metres);
  options.max_marker_movement = setup.max_marker_movement * metres;  // the setup gives it in the trial's unit
  // from_file tasks: the coordinate file's spline at the placement's time, the start of its
  // range within the trial (OpenSim's state time for the assembly).
  if (!from_file.empty()) {
    const double at = trial.time.size() > 0 ? std::max(setup.place_start, trial.time[0]) : setup.place_start;
    const Eigen::MatrixXd v = CoordinateFileValues(model, setup.coordinate_file, from_file, {at});
    for (size_t k = 0; k < from_file.size(); ++k) coordinates[from_file_task[k]].value = v(static_cast<Eigen::Index>(k), 0);
  }
  MarkerPlacement p = PlaceMarkers(model, trial, markers, coordinates, options);
  for (const std::string& n : p.notes) cb.Warn(n);
  return p;
}

}  // namespace

ScaleToolRun RunScaleTool(const ScaleToolSettings& in, const ToolCallbacks& cb) {
  if (in.setup_file.empty()) throw std::invalid_argument("no setup: give --setup with an OpenSim ScaleTool setup file");
  ScaleSetup setup = ReadScaleSetup(in.setup_file);
  // The results folder takes the outputs the setup names; a path given on its own (the scaled
  // model here, the final model below) is written where it says.
  if (!in.results_dir.empty())
    for (std::string* out : {&setup.scaled_model_file, &setup.scale_file, &setup.motion_file, &setup.placed_model_file, &setup.marker_set_output_file})
      if (!out->empty()) *out = (std::filesystem::path(in.results_dir) / std::filesystem::path(*out).filename()).string();
  if (!in.scaled_model.empty()) setup.scaled_model_file = in.scaled_model;
  if (setup.model_file.empty()) throw ParseError(in.setup_file, "the GenericModelMaker names no <model_file>");
  Model model = ReadOsim(setup.model_file);
  for (const std::string& w : model.warnings) cb.Warn(w);
  if (!setup.marker_set_file.empty()) UpdateMarkerSet(model, setup.marker_set_file);

  ScaleToolRun run;
  const bool scale = setup.scale_apply && !in.marker_placement_only;
  std::ostringstream summary;
  if (scale) {
    run.scales = ScaleFactors(model, setup, in.setup_file, cb);
    ScaleModelOptions options;
    options.preserve_mass_distribution = setup.preserve_mass_distribution;
    options.final_mass = setup.mass;
    run.scaled = ScaleModel(model, run.scales, options);
    double mass = 0;
    for (const Body& b : run.scaled.bodies) mass += b.mass;
    summary << "scaled " << run.scaled.num_bodies() - 1 << " bodies (total mass " << mass << " kg)";
  } else {
    run.scaled = model;
  }
  run.placed = run.scaled;
  if (setup.place_apply) {
    MarkerPlacement p = Place(run.scaled, setup, in.setup_file, cb);
    run.placed = std::move(p.model);
    run.static_pose = p.q;
    summary << (scale ? "; " : "") << "placed " << run.placed.markers.size() << " markers (static pose RMS error " << p.fit.rms_error * 1e3
            << " mm, max " << p.fit.max_error * 1e3 << " mm)";
    if (p.fit.status != Status::kOk) run.failed = 1, run.failure = "the static pose did not converge";
    run.frames = 1;
  }
  const std::string final_model = !in.output_model.empty() ? in.output_model : setup.place_apply ? setup.placed_model_file : setup.scaled_model_file;
  std::vector<std::string> inputs = {in.setup_file, setup.model_file, setup.marker_set_file, setup.scale_marker_file, setup.place_marker_file};
  auto add = [&](const std::string& path, std::string text) {
    if (path.empty()) return;
    RefuseOverwrite(path, inputs);
    for (const ToolOutput& o : run.outputs)
      if (o.path == path) return;  // the final model named twice
    run.outputs.emplace_back(path, std::move(text));
  };
  if (scale) {
    add(setup.place_apply || final_model != setup.scaled_model_file ? setup.scaled_model_file : final_model, FormatOsim(run.scaled));
    add(setup.scale_file, FormatScaleSet(run.scales));
  }
  add(final_model, FormatOsim(setup.place_apply ? run.placed : run.scaled));
  if (setup.place_apply) {
    if (!setup.motion_file.empty()) {
      RefuseOverwrite(setup.motion_file, inputs);
      const double t0 = setup.place_start;
      run.outputs.emplace_back(setup.motion_file, StaticPoseTable(run.placed, t0, run.static_pose));
    }
    add(setup.marker_set_output_file, FormatMarkerSet(run.placed));
  }
  if (run.outputs.empty()) throw std::invalid_argument("nothing to write: give -o or a setup that names an output model");
  std::string names;
  for (const ToolOutput& o : run.outputs) names += (names.empty() ? "" : ", ") + o.path;
  run.summary = summary.str() + "; wrote " + names;
  return run;
}

}  // namespace msk
