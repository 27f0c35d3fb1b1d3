// OpenSim's tools as msk-ik, msk-id, msk-so, msk-ma and msk-scale run them, called with the same
// arguments (their flags' names, snake_case) and returning their outputs in memory: a
// ToolResult maps each output path to its Table (or document), and writes them all together
// on request. The runs release the GIL; `progress(done, total)` is called back with it taken.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "msk_bindings.hpp"
#include "msk/tool/inverse_dynamics_tool.hpp"
#include "msk/tool/inverse_kinematics_tool.hpp"
#include "msk/tool/muscle_analysis_tool.hpp"
#include "msk/tool/scale_tool.hpp"
#include "msk/tool/emg_tools.hpp"
#include "msk/tool/static_optimization_tool.hpp"
#include "msk/tool/tool_run.hpp"

namespace bindings {
namespace {

// A tool's run with what it warned about; a scale run also keeps its final model.
struct ToolResult {
  msk::ToolRun run;
  std::vector<std::string> warnings;
  std::shared_ptr<msk::Model> model;
};

// "name=value" items, the form the tools' settings (and the command lines) take.
std::vector<std::string> Items(const std::map<std::string, double>& values) {
  std::vector<std::string> out;
  char number[32];
  for (const auto& [name, v] : values) {
    std::snprintf(number, sizeof number, "%.17g", v);  // 17 digits: the value the tool parses is v itself
    out.push_back(name + "=" + number);
  }
  return out;
}

template <typename Run>
ToolResult RunTool(const py::object& progress, Run&& run) {
  ToolResult r;
  msk::ToolCallbacks callbacks;
  callbacks.warn = [&r](const std::string& line) { r.warnings.push_back(line); };
  callbacks.progress = CallWithGil<int, int>(progress);
  py::gil_scoped_release release;
  run(callbacks, r);
  return r;
}

}  // namespace

void BindTools(py::module_& m) {
  py::class_<ToolResult>(m, "ToolResult", "What a tool computed: its outputs by path, in memory, and a summary.")
      .def_property_readonly("outputs",
                             [](const ToolResult& r) {
                               py::dict d;
                               for (const msk::ToolOutput& o : r.run.outputs) {
                                 if (o.text.empty()) d[py::str(o.path)] = o.table;
                                 else d[py::str(o.path)] = o.text;
                               }
                               return d;
                             },
                             "Output path → Table (or the document's text, for models and marker or scale sets), in the order listed.")
      .def_property_readonly("frames", [](const ToolResult& r) { return r.run.frames; })
      .def_property_readonly("failed", [](const ToolResult& r) { return r.run.failed; }, "Frames that did not converge or could not be solved.")
      .def_property_readonly("ms_per_frame", [](const ToolResult& r) { return r.run.ms_per_frame; })
      .def_property_readonly("summary", [](const ToolResult& r) { return r.run.summary; })
      .def_property_readonly("failure", [](const ToolResult& r) { return r.run.failure; })
      .def_readonly("warnings", &ToolResult::warnings)
      .def_readonly("model", &ToolResult::model, "run_scale: the final model (after marker placement when it applied); else None.")
      .def(
          "write", [](const ToolResult& r) { msk::WriteToolOutputs(r.run); },
          "Writes every output together (all files appear, or none does), creating their folders.")
      .def("__repr__", [](const ToolResult& r) { return "<msk.ToolResult: " + r.run.summary + ">"; });

  m.def(
      "run_ik",
      [](std::string model, std::string markers, std::string output, std::string setup, std::map<std::string, double> weights,
         std::map<std::string, double> lock, std::optional<std::vector<double>> time_range, int max_iterations, std::string errors,
         std::string coordinates, py::object progress) {
        msk::InverseKinematicsToolSettings s;
        s.model_file = std::move(model);
        s.marker_file = std::move(markers);
        s.output_file = std::move(output);
        s.setup_file = std::move(setup);
        s.errors_file = std::move(errors);
        s.coordinate_file = std::move(coordinates);
        s.weights = Items(weights);
        s.lock = Items(lock);
        s.time_range = std::move(time_range);
        s.max_iterations = max_iterations;
        return RunTool(progress, [&](const msk::ToolCallbacks& c, ToolResult& r) { r.run = msk::RunInverseKinematicsTool(s, c); });
      },
      py::arg("model") = "", py::arg("markers") = "", py::arg("output") = "", py::arg("setup") = "", py::arg("weights") = std::map<std::string, double>{},
      py::arg("lock") = std::map<std::string, double>{}, py::arg("time_range") = py::none(), py::arg("max_iterations") = 100, py::arg("errors") = "",
      py::arg("coordinates") = "", py::arg("progress") = py::none(),
      "msk-ik: OpenSim's InverseKinematicsTool. weights {marker: w} (0 leaves one out), lock {coordinate: value} (degrees for rotations), "
      "coordinates: the file from_file coordinate tasks follow (default: the setup's coordinate_file). Outputs: the motion (.mot, degrees) and the per-frame marker errors with a status column.");

  m.def(
      "run_id",
      [](std::string model, std::string coordinates, std::string output, std::string setup, std::string external_loads,
         std::optional<double> lowpass, std::optional<std::vector<double>> time_range, std::optional<std::vector<std::string>> exclude_forces,
         bool limit_forces, bool exact_coupled_rotations, py::object progress) {
        msk::InverseDynamicsToolSettings s;
        s.model_file = std::move(model);
        s.coordinates_file = std::move(coordinates);
        s.output_file = std::move(output);
        s.setup_file = std::move(setup);
        s.external_loads_file = std::move(external_loads);
        s.lowpass_cutoff = lowpass;
        s.time_range = std::move(time_range);
        s.forces_to_exclude = std::move(exclude_forces);
        s.coordinate_limit_forces = limit_forces;
        s.exact_coupled_rotations = exact_coupled_rotations;
        return RunTool(progress, [&](const msk::ToolCallbacks& c, ToolResult& r) { r.run = msk::RunInverseDynamicsTool(s, c); });
      },
      py::arg("model") = "", py::arg("coordinates") = "", py::arg("output") = "", py::arg("setup") = "", py::arg("external_loads") = "",
      py::arg("lowpass") = py::none(), py::arg("time_range") = py::none(), py::arg("exclude_forces") = py::none(), py::arg("limit_forces") = true,
      py::arg("exact_coupled_rotations") = false, py::arg("progress") = py::none(),
      "msk-id: OpenSim's InverseDynamicsTool. lowpass: Hz (negative: none). Output: generalized forces (.sto).");

  m.def(
      "run_so",
      [](std::string model, std::string coordinates, std::string output, std::string setup, std::string external_loads,
         std::string fix_activations, std::optional<std::string> objective, std::optional<std::string> force_model, std::optional<double> exponent,
         std::optional<double> lowpass, std::optional<int> every, std::optional<std::vector<double>> time_range,
         std::optional<std::vector<std::string>> force_set, std::map<std::string, double> reserves, double skip_below, bool limit_forces,
         py::object progress) {
        msk::StaticOptimizationToolSettings s;
        s.model_file = std::move(model);
        s.coordinates_file = std::move(coordinates);
        s.output_folder = std::move(output);
        s.setup_file = std::move(setup);
        s.external_loads_file = std::move(external_loads);
        s.fixed_activations_file = std::move(fix_activations);
        s.objective = std::move(objective);
        s.force_model = std::move(force_model);
        s.exponent = exponent;
        s.lowpass_cutoff = lowpass;
        s.every = every;
        s.time_range = std::move(time_range);
        s.force_set_files = std::move(force_set);
        s.reserves = Items(reserves);
        s.skip_below = skip_below;
        s.coordinate_limit_forces = limit_forces;
        return RunTool(progress, [&](const msk::ToolCallbacks& c, ToolResult& r) { r.run = msk::RunStaticOptimizationTool(s, c); });
      },
      py::arg("model") = "", py::arg("coordinates") = "", py::arg("output") = "", py::arg("setup") = "", py::arg("external_loads") = "",
      py::arg("fix_activations") = "", py::arg("objective") = py::none(), py::arg("force_model") = py::none(), py::arg("exponent") = py::none(),
      py::arg("lowpass") = py::none(), py::arg("every") = py::none(), py::arg("time_range") = py::none(), py::arg("force_set") = py::none(),
      py::arg("reserves") = std::map<std::string, double>{}, py::arg("skip_below") = 0.1, py::arg("limit_forces") = true,
      py::arg("progress") = py::none(),
      "msk-so: OpenSim's StaticOptimization. objective 'torque' or 'opensim'; force_model 'flv' or 'ideal'; reserves {coordinate: "
      "optimal force}; fix_activations: a .sto of activations to hold. Outputs (in the folder `output`): activations, forces, status.");

  m.def(
      "run_muscle_analysis",
      [](std::string model, std::string coordinates, std::string output, std::vector<std::string> muscles, std::optional<double> activation,
         bool opensim_moment_arms, std::string paths, py::object progress) {
        msk::MuscleAnalysisToolSettings s;
        s.model_file = std::move(model);
        s.coordinates_file = std::move(coordinates);
        s.output_folder = std::move(output);
        s.muscles = std::move(muscles);
        s.activation = activation;
        s.opensim_moment_arms = opensim_moment_arms;
        s.paths = std::move(paths);
        return RunTool(progress, [&](const msk::ToolCallbacks& c, ToolResult& r) { r.run = msk::RunMuscleAnalysisTool(s, c); });
      },
      py::arg("model") = "", py::arg("coordinates") = "", py::arg("output") = "", py::arg("muscles") = std::vector<std::string>{},
      py::arg("activation") = py::none(), py::arg("opensim_moment_arms") = false, py::arg("paths") = "opensim", py::arg("progress") = py::none(),
      "msk-ma: OpenSim's MuscleAnalysis — lengths and moment arms (and, with activation, the fibre-tendon equilibrium).");

  m.def(
      "run_scale",
      [](std::string setup, std::string output, std::string scaled_model, std::string results_dir, bool marker_placement_only,
         py::object progress) {
        msk::ScaleToolSettings s;
        s.setup_file = std::move(setup);
        s.output_model = std::move(output);
        s.scaled_model = std::move(scaled_model);
        s.results_dir = std::move(results_dir);
        s.marker_placement_only = marker_placement_only;
        return RunTool(progress, [&](const msk::ToolCallbacks& c, ToolResult& r) {
          msk::ScaleToolRun run = msk::RunScaleTool(s, c);
          r.model = std::make_shared<msk::Model>(std::move(run.placed));
          r.run = std::move(run);
        });
      },
      py::arg("setup"), py::arg("output") = "", py::arg("scaled_model") = "", py::arg("results_dir") = "", py::arg("marker_placement_only") = false,
      py::arg("progress") = py::none(), "msk-scale: OpenSim's ScaleTool (GenericModelMaker, ModelScaler, MarkerPlacer) from its setup file.");

  const msk::EmgProcessOptions kProcess;
  m.def(
      "run_emg_process",
      [](std::vector<std::string> emg, std::string output, std::vector<std::string> channels, int order, double cutoff, double trim, double rms_window,
         double rms_hop, double rest_from, double rest_to) {
        msk::EmgProcessOptions o;
        o.emg = std::move(emg);
        o.output = std::move(output);
        o.channels = std::move(channels);
        o.order = order;
        o.cutoff = cutoff;
        o.trim = trim;
        o.rms_window = rms_window;
        o.rms_hop = rms_hop;
        o.rest_from = rest_from;
        o.rest_to = rest_to;
        return RunTool(py::none(), [&](const msk::ToolCallbacks&, ToolResult& r) { r.run = msk::RunEmgProcess(o); });
      },
      py::arg("emg"), py::arg("output"), py::arg("channels") = std::vector<std::string>{}, py::arg("order") = kProcess.order,
      py::arg("cutoff") = kProcess.cutoff, py::arg("trim") = kProcess.trim, py::arg("rms_window") = kProcess.rms_window, py::arg("rms_hop") = kProcess.rms_hop,
      py::arg("rest_from") = kProcess.rest_from, py::arg("rest_to") = kProcess.rest_to,
      "msk-emg process: per recording the rectified signal, envelope (full and trimmed), sliding RMS, and the range normalisation "
      "over them; the CSV documents in memory (ToolResult.outputs), written by .write().");
  const msk::EmgFatigueOptions kFatigue;
  m.def(
      "run_emg_fatigue",
      [](std::vector<std::string> emg, std::string output, std::vector<std::string> channels, int segment, int overlap, int parts, double smooth_sigma,
         int smooth_window) {
        msk::EmgFatigueOptions o;
        o.emg = std::move(emg);
        o.output = std::move(output);
        o.channels = std::move(channels);
        o.segment = segment;
        o.overlap = overlap;
        o.parts = parts;
        o.smooth_sigma = smooth_sigma;
        o.smooth_window = smooth_window;
        return RunTool(py::none(), [&](const msk::ToolCallbacks&, ToolResult& r) { r.run = msk::RunEmgFatigue(o); });
      },
      py::arg("emg"), py::arg("output"), py::arg("channels") = std::vector<std::string>{}, py::arg("segment") = kFatigue.segment,
      py::arg("overlap") = kFatigue.overlap, py::arg("parts") = kFatigue.parts, py::arg("smooth_sigma") = kFatigue.smooth_sigma,
      py::arg("smooth_window") = kFatigue.smooth_window,
      "msk-emg fatigue: Welch PSD and FFT per part of each recording, mean and peak frequencies, first-vs-last ANOVA; CSV documents in memory.");
  const msk::GripApplyOptions kApply;
  m.def(
      "run_apply_grip",
      [](std::string model, std::string force, std::vector<double> force_range, std::string output, std::vector<std::string> channels,
         std::vector<std::string> muscles) {
        msk::GripApplyOptions o;
        o.model = std::move(model);
        o.force = std::move(force);
        o.force_range = std::move(force_range);
        o.output = std::move(output);
        o.channels = std::move(channels);
        o.muscles = std::move(muscles);
        return RunTool(py::none(), [&](const msk::ToolCallbacks&, ToolResult& r) { r.run = msk::RunGripApply(o); });
      },
      py::arg("model"), py::arg("force"), py::arg("force_range"), py::arg("output"), py::arg("channels") = std::vector<std::string>{},
      py::arg("muscles") = kApply.muscles,
      "msk-emg apply-grip: a grip-force trace through the grip model into the FDP/EDC activation table (msk-so --fix-activations).");
}

}  // namespace bindings
