// Movement primitives and intent inference for Python: the DMP (learn, roll out) and pHRIP
// (thesis §4.3–4.4: train on demonstrations, infer from the start of a new interaction).

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "phri/mp/dmp.hpp"
#include "phri/mp/intent_evaluation.hpp"
#include "phri/mp/phrip.hpp"
#include "phri_bindings.hpp"

namespace bindings {
namespace {

phri::DmpLearner Learner(const std::string& name) {
  if (name == "lai") return phri::DmpLearner::kLaiRatio;
  if (name == "least-squares") return phri::DmpLearner::kLeastSquares;
  throw std::invalid_argument("learner must be 'lai' or 'least-squares', not '" + name + "'");
}

phri::PhripObservation Observation(const std::string& name) {
  if (name == "force") return phri::PhripObservation::kForceOnly;
  if (name == "trajectory") return phri::PhripObservation::kTrajectoryOnly;
  if (name == "force+trajectory") return phri::PhripObservation::kForceAndTrajectory;
  throw std::invalid_argument("observation must be 'force', 'trajectory' or 'force+trajectory', not '" + name + "'");
}

py::list EvaluateIntentCells(const std::string& task, const std::vector<double>& fractions, int train_per_label, int test_per_label, std::uint64_t seed,
                             int cv_folds, bool thesis_protocol) {
  if (task != "two-targets" && task != "obstacle") throw std::invalid_argument("task must be 'two-targets' or 'obstacle', not '" + task + "'");
  phri::IntentEvaluationOptions o;
  o.observed_fractions = fractions;
  o.train_per_label = train_per_label;
  o.test_per_label = test_per_label;
  o.seed = seed;
  o.cv_folds = cv_folds;
  o.thesis_protocol = thesis_protocol;
  phri::IntentEvaluation e;
  {
    py::gil_scoped_release release;
    e = phri::EvaluateIntent(task == "two-targets" ? phri::IntentTask::kTwoTargets : phri::IntentTask::kObstacle, o);
  }
  py::list cells;
  for (const phri::IntentCell& c : e.cells) {
    Eigen::VectorXd rmse(static_cast<Eigen::Index>(c.trials.size())), dtw(rmse.size());
    std::vector<bool> clear;
    for (size_t k = 0; k < c.trials.size(); ++k) {
      rmse[static_cast<Eigen::Index>(k)] = c.trials[k].rmse;
      dtw[static_cast<Eigen::Index>(k)] = c.trials[k].dtw;
      clear.push_back(c.trials[k].correct_clear);
    }
    cells.append(py::dict(py::arg("method") = std::string(phri::to_string(c.method)), py::arg("fraction") = c.fraction,
                          py::arg("force_variance") = c.force_variance, py::arg("position_variance") = c.position_variance,
                          py::arg("cv_curve") = c.cv_curve, py::arg("rmse") = rmse, py::arg("dtw") = dtw, py::arg("correct_clear") = clear));
  }
  return cells;
}

}  // namespace

void BindMotionPrimitives(py::module_& m) {
  m.def("evaluate_intent", &EvaluateIntentCells, py::arg("task") = "two-targets", py::arg("fractions") = std::vector<double>{0.1, 0.2, 0.3, 0.5},
        py::arg("train_per_label") = 45, py::arg("test_per_label") = 14, py::arg("seed") = 1, py::arg("cv_folds") = 3, py::arg("thesis_protocol") = true,
        "phri-mp evaluate (docs/intent_evaluation.md): IP, pHRIP (force) and pHRIP (force + trajectory) against the prior mean on "
        "generated trials of a task ('two-targets' or 'obstacle'), each method's σ² cross-validated; one dict per method and observed "
        "fraction with the per-test-trial continuation RMSE and DTW (m). Deterministic for a seed.");
  py::class_<phri::DmpParameters>(m, "DmpParameters", "DMP settings (thesis eq 2.17–2.24); tau and D default to LaiTau(samples) and K/4.")
      .def(py::init([](double alpha, int num_basis, double width, double rate, std::optional<double> tau, double K, std::optional<double> D) {
             return phri::DmpParameters{alpha, num_basis, width, rate, tau, K, D};
           }),
           py::arg("alpha") = 0.8, py::arg("num_basis") = 30, py::arg("width") = 0.55, py::arg("rate") = 100.0, py::arg("tau") = py::none(),
           py::arg("K") = 80.0, py::arg("D") = py::none())
      .def_readwrite("alpha", &phri::DmpParameters::alpha)
      .def_readwrite("num_basis", &phri::DmpParameters::num_basis)
      .def_readwrite("width", &phri::DmpParameters::width)
      .def_readwrite("rate", &phri::DmpParameters::rate)
      .def_readwrite("tau", &phri::DmpParameters::tau)
      .def_readwrite("K", &phri::DmpParameters::K)
      .def_readwrite("D", &phri::DmpParameters::D);
  py::class_<phri::DmpLearned>(m, "Dmp", "A learned DMP: its tau, K, D and weights (basis functions × DoF).")
      .def_readonly("tau", &phri::DmpLearned::tau)
      .def_readonly("K", &phri::DmpLearned::K)
      .def_readonly("D", &phri::DmpLearned::D)
      .def_readonly("weights", &phri::DmpLearned::weights)
      .def_readonly("forcing", &phri::DmpLearned::forcing, "The forcing term learning fitted (samples × DoF).");
  m.def(
      "learn_dmp",
      [](const Eigen::MatrixXd& positions, const phri::DmpParameters& p, const std::string& learner) { return phri::LearnDmp(positions, p, Learner(learner)); },
      py::arg("positions"), py::arg("parameters") = phri::DmpParameters{}, py::arg("learner") = "lai",
      "Learns a DMP from a demonstration (samples × DoF): the reference code's per-basis ratio ('lai') or least squares.");
  m.def(
      "rollout_dmp",
      [](const phri::DmpLearned& dmp, int num_samples, const Eigen::MatrixXd& observation, const Eigen::VectorXd& goal, std::optional<double> tau,
         std::optional<double> K, std::optional<double> D) {
        const phri::DmpRollout r = phri::RolloutDmp(dmp, num_samples, observation, goal, {tau, K, D});
        return py::dict(py::arg("position") = r.position, py::arg("velocity") = r.velocity, py::arg("acceleration") = r.acceleration,
                        py::arg("phase") = r.phase, py::arg("tau") = r.tau);
      },
      py::arg("dmp"), py::arg("num_samples"), py::arg("observation"), py::arg("goal"), py::arg("tau") = py::none(), py::arg("K") = py::none(),
      py::arg("D") = py::none(), "num_samples from an observed prefix (at least 2 samples × DoF) towards goal.");

  py::class_<phri::Phrip>(m, "Phrip", "Interaction Primitives and pHRIP over demonstrations of (positions, forces) on one clock.")
      .def(py::init([](const std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>>& demos, const phri::DmpParameters& dmp, const std::string& learner,
                       int force_samples, double ridge, int rollout_samples) {
             std::vector<phri::PhripDemonstration> d;
             for (const auto& [positions, forces] : demos) d.push_back({positions, forces});
             phri::PhripOptions o;
             o.dmp = dmp;
             o.learner = Learner(learner);
             o.force_samples = force_samples;
             o.ridge = ridge;
             o.rollout_samples = rollout_samples;
             return phri::Phrip(d, o);
           }),
           py::arg("demonstrations"), py::arg("dmp") = phri::DmpParameters{}, py::arg("learner") = "least-squares", py::arg("force_samples") = 100,
           py::arg("ridge") = 1e-6, py::arg("rollout_samples") = 0,
           "demonstrations: a list of (positions samples × DoF, forces samples × force DoF) pairs.")
      .def_property_readonly("num_dof", &phri::Phrip::num_dof)
      .def_property_readonly("num_force_dof", &phri::Phrip::num_force_dof)
      .def_property_readonly("prior_mean", [](const phri::Phrip& p) { return Eigen::VectorXd(p.prior().mean); }, "μ_θ of the demonstrations (eq 4.4).")
      .def(
          "infer",
          [](const phri::Phrip& p, const Eigen::MatrixXd& positions, const Eigen::MatrixXd& forces, const Eigen::MatrixXd& reference,
             const std::string& observation, double noise_variance, double trajectory_variance, std::optional<Eigen::VectorXd> goal) {
            phri::PhripInference r;
            {
              py::gil_scoped_release release;
              r = p.Infer(positions, forces, reference, Observation(observation), noise_variance, trajectory_variance, goal ? &*goal : nullptr);
            }
            return py::dict(py::arg("theta") = r.theta, py::arg("phase") = r.phase, py::arg("phase_index") = r.phase_index,
                            py::arg("trajectory") = r.trajectory, py::arg("continuation_start") = r.ContinuationStart());
          },
          py::arg("positions"), py::arg("forces"), py::arg("reference"), py::arg("observation") = "force", py::arg("noise_variance") = 1.0,
          py::arg("trajectory_variance") = -1.0, py::arg("goal") = py::none(),
          "From the first samples of a new interaction (positions, forces on one clock) and a reference for the phase: the posterior mean "
          "θ, the phase, and the trajectory it generates (continuing at continuation_start). observation: 'force', 'trajectory' or "
          "'force+trajectory'.")
      .def("trajectory", &phri::Phrip::Trajectory, py::arg("theta"), py::arg("start"), "The DMP rollout of θ from `start`.");
}

}  // namespace bindings
