// Inverse kinematics and inverse dynamics on arrays in memory (the tools, msk_tools.cpp, take
// files): the libraries' own frame loops (RunMarkerIk, RunInverseDynamics), GIL released.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "msk_bindings.hpp"
#include "msk/core/frame_range.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/external_loads.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/inverse_dynamics_run.hpp"
#include "msk/ik/marker_ik.hpp"
#include "msk/ik/marker_ik_run.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/trc_file.hpp"
#include "msk/so/static_optimization_run.hpp"

namespace bindings {
namespace {

py::dict InverseKinematics(const msk::Model& model, msk::MarkerTable markers, const std::map<std::string, double>& weights,
                           const std::optional<Eigen::VectorXd>& q_start, int max_iterations, const py::object& progress) {
  markers.ConvertUnits(msk::LengthUnit::kMetre);
  for (const auto& [name, w] : weights) {
    if (model.FindMarker(name) < 0) throw std::invalid_argument("weights: the model has no marker '" + name + "'");
    if (!(w >= 0)) throw std::invalid_argument("weights: '" + name + "' must be 0 or more");
  }
  // Every model marker the trial has, at weight 1 unless `weights` says otherwise (0 leaves it out).
  std::vector<msk::IkMarkerTask> tasks;
  std::vector<int> column(model.markers.size(), -1);
  for (size_t k = 0; k < model.markers.size(); ++k) {
    column[k] = markers.FindMarker(model.markers[k].name);
    const auto w = weights.find(model.markers[k].name);
    const double weight = w == weights.end() ? 1.0 : w->second;
    if (column[k] >= 0 && weight > 0) tasks.push_back({static_cast<int>(k), weight});
  }
  if (tasks.empty()) throw std::invalid_argument("inverse_kinematics: no marker of the model is in the marker table");
  Eigen::VectorXd q0 = q_start ? *q_start : model.DefaultCoordinates();
  if (q0.size() != model.num_coordinates()) throw std::invalid_argument("q_start must have one entry per coordinate");
  msk::IkOptions options;
  options.max_iterations = max_iterations;
  msk::MarkerIk ik(model, tasks, {}, options);
  msk::IkRunOptions run;
  run.search_first_frame = !q_start;  // a default pose is a guess only, as in msk-ik
  const auto report = CallWithGil<int, int>(progress);
  const int frames = markers.num_frames();
  if (report) run.on_frame = [&](int f, const msk::IkFrameResult&, const Eigen::VectorXd&) { report(f + 1, frames); };
  msk::IkTrajectory out;
  {
    py::gil_scoped_release release;
    out = msk::RunMarkerIk(ik, frames, q0, static_cast<int>(model.markers.size()), [&](int f, Eigen::Matrix3Xd& targets) {
      for (size_t k = 0; k < column.size(); ++k)
        targets.col(static_cast<Eigen::Index>(k)) =
            column[k] >= 0 ? markers.position(f, column[k]) : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    }, run);
  }
  return py::dict(py::arg("time") = markers.time, py::arg("q") = Eigen::MatrixXd(out.q.transpose()), py::arg("errors") = out.errors,
                  py::arg("error_labels") = msk::IkErrorLabels(), py::arg("failed") = out.failed);
}

Eigen::MatrixXd InverseDynamics(const msk::Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, double lowpass,
                                const std::string& external_loads, bool limit_forces, const py::object& progress) {
  if (q.cols() != model.num_coordinates() || q.rows() != time.size())
    throw std::invalid_argument("poses must be frames (" + std::to_string(time.size()) + ") x coordinates (" + std::to_string(model.num_coordinates()) + ")");
  const msk::SmoothedCoordinates smoothed = msk::SmoothCoordinates(time, q, lowpass);
  const msk::ExternalLoadSet loads = external_loads.empty() ? msk::ExternalLoadSet() : msk::ReadExternalLoadSet(model, external_loads);
  msk::InverseDynamicsOptions options;
  options.coordinate_limit_forces = limit_forces;
  msk::InverseDynamics id(model, options);
  msk::InverseDynamicsRunOptions run;
  const auto report = CallWithGil<int, int>(progress);
  const int frames = static_cast<int>(smoothed.t.size());
  if (report) run.progress = [&](int done) { report(done, frames); };
  py::gil_scoped_release release;
  return msk::RunInverseDynamics(id, smoothed, loads, msk::FrameIndices({0, frames - 1}), run);
}

py::dict StaticOptimization(const msk::Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, double lowpass,
                            const std::string& external_loads, const std::string& objective, const std::string& force_model, double exponent,
                            const std::map<std::string, double>& reserves, const std::optional<msk::Table>& fixed_activations, double skip_below,
                            bool limit_forces, const py::object& progress) {
  if (q.cols() != model.num_coordinates() || q.rows() != time.size())
    throw std::invalid_argument("poses must be frames (" + std::to_string(time.size()) + ") x coordinates (" + std::to_string(model.num_coordinates()) + ")");
  if (objective != "torque" && objective != "opensim") throw std::invalid_argument("objective must be 'torque' or 'opensim', not '" + objective + "'");
  if (force_model != "flv" && force_model != "ideal") throw std::invalid_argument("force_model must be 'flv' or 'ideal', not '" + force_model + "'");
  msk::StaticOptimizationOptions o;
  o.objective = objective == "opensim" ? msk::SoObjective::kOpenSim : msk::SoObjective::kTorque;
  o.force_model = force_model == "ideal" ? msk::SoForceModel::kIdeal : msk::SoForceModel::kForceLengthVelocity;
  o.exponent = exponent;
  o.skip_below = skip_below;
  for (const auto& [name, force] : reserves) o.reserves.push_back({model.GetCoordinate(name), force});
  msk::InverseDynamicsOptions id;
  id.coordinate_limit_forces = limit_forces;
  // OpenSim's StaticOptimization differentiates a spline of the speeds (as msk-so does for it).
  const msk::SmoothedCoordinates smoothed =
      msk::SmoothCoordinates(time, q, lowpass, objective == "opensim" ? msk::AccelerationSource::kSpeedSpline : msk::AccelerationSource::kCoordinateSpline);
  const msk::ExternalLoadSet loads = external_loads.empty() ? msk::ExternalLoadSet() : msk::ReadExternalLoadSet(model, external_loads);
  const int frames = static_cast<int>(smoothed.t.size());
  const auto report = CallWithGil<int, int>(progress);
  std::vector<std::string> actuators;
  msk::SoTrajectory r;
  {
    py::gil_scoped_release release;
    r = msk::RunMotionStaticOptimization(model, smoothed, loads, msk::FrameIndices({0, frames - 1}), o, id, fixed_activations ? &*fixed_activations : nullptr,
                                         "fixed_activations", report ? [&](int f, int, const msk::SoFrameResult&) { report(f + 1, frames); }
                                                                     : std::function<void(int, int, const msk::SoFrameResult&)>(),
                                         &actuators);
  }
  return py::dict(py::arg("time") = r.time, py::arg("activation") = r.activation, py::arg("force") = r.force, py::arg("status") = r.status,
                  py::arg("status_labels") = msk::SoStatusLabels(), py::arg("actuators") = actuators, py::arg("failed") = r.failed);
}

}  // namespace

void BindMotion(py::module_& m) {
  m.def("static_optimization", &StaticOptimization, py::arg("model"), py::arg("time"), py::arg("poses"), py::arg("lowpass") = -1.0,
        py::arg("external_loads") = "", py::arg("objective") = "torque", py::arg("force_model") = "flv", py::arg("exponent") = 2.0,
        py::arg("reserves") = std::map<std::string, double>{}, py::arg("fixed_activations") = py::none(), py::arg("skip_below") = 0.1,
        py::arg("limit_forces") = true, py::arg("progress") = py::none(),
        "Inverse dynamics, then static optimisation, along poses (frames × coordinates, rad/m) at `time`, as msk-so: objective 'torque' "
        "or 'opensim', force_model 'flv' or 'ideal', reserves {coordinate: optimal force}, fixed_activations a Table of actuator columns "
        "to hold (the grip override). Returns a dict: time, activation and force (frames × actuators), status (frames × status_labels), "
        "actuators, failed (frames not solved, each reported in its status row).");
  m.def("inverse_kinematics", &InverseKinematics, py::arg("model"), py::arg("markers"), py::arg("weights") = std::map<std::string, double>{},
        py::arg("q_start") = py::none(), py::arg("max_iterations") = 100, py::arg("progress") = py::none(),
        "Marker IK on a MarkerTable in memory: every model marker the table has, weight 1 unless `weights` says (0 leaves one out); "
        "each frame warm-started from the last, the first searched from several starts unless q_start is given. Returns a dict: "
        "time, q (frames × coordinates, rad/m), errors (frames × error_labels, with a status column), failed.");
  m.def("inverse_dynamics", &InverseDynamics, py::arg("model"), py::arg("time"), py::arg("poses"), py::arg("lowpass") = -1.0,
        py::arg("external_loads") = "", py::arg("limit_forces") = true, py::arg("progress") = py::none(),
        "Generalized forces (frames × coordinates) along poses (frames × coordinates, rad/m) at `time`: coordinates smoothed and "
        "differentiated as OpenSim's InverseDynamicsTool does (lowpass Hz, negative: none), external_loads an OpenSim ExternalLoads "
        "file, the model's coordinate limit forces included unless limit_forces is False.");
}

}  // namespace bindings
