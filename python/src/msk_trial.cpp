// The coupled human-arm/robot trial for Python: phri-sim's simulation with known truth
// (trial::SimulateTrial, written to a folder with its manifest) and msk-trial's analysis from a
// manifest (trial::AnalyseTrial), the tables in memory, written on request as the tool writes them.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "msk_bindings.hpp"
#include "trial/analysis.hpp"
#include "trial/fitts_trials.hpp"
#include "trial/grip_session_simulation.hpp"
#include "trial/intent.hpp"
#include "trial/intent_model_evaluation.hpp"
#include "trial/intent_training.hpp"
#include "trial/interaction.hpp"
#include "trial/manifest.hpp"
#include "trial/simulation.hpp"
#include "msk/io/atomic_file.hpp"
#include "phri/io/phrip_model_file.hpp"

namespace bindings {

void BindTrial(py::module_& m) {
  const trial::TrialSpec kSpec;  // phri-sim's defaults are the library's
  const trial::IntentTrainingOptions kTraining;  // and phri-mp train's
  m.def(
      "train_intent_model",
      [](const std::vector<std::string>& trials, const std::string& output, int basis, int force_samples, double ridge, double force_variance,
         double trajectory_variance, int cv_folds, double cv_fraction, const std::string& space) {
        trial::IntentTrainingOptions o;
        o.space = trial::ParseIntentSpace(space);
        o.basis = basis;
        o.force_samples = force_samples;
        o.ridge = ridge;
        o.force_variance = force_variance;
        o.trajectory_variance = trajectory_variance;
        o.cv_folds = cv_folds;
        o.cv_fraction = cv_fraction;
        phri::PhripModelFile model;
        {
          py::gil_scoped_release release;
          model = trial::TrainIntentModel(trials, o);
          msk::WriteFileAtomically(output, [&](std::ostream& out) { phri::WritePhripModel(out, model); });
        }
        return py::dict(py::arg("demonstrations") = model.demonstrations.size(), py::arg("force_variance") = model.force_variance,
                        py::arg("trajectory_variance") = model.trajectory_variance, py::arg("output") = output);
      },
      py::arg("trials"), py::arg("output"), py::arg("basis") = kTraining.basis, py::arg("force_samples") = kTraining.force_samples,
      py::arg("ridge") = kTraining.ridge, py::arg("force_variance") = kTraining.force_variance, py::arg("trajectory_variance") = kTraining.trajectory_variance,
      py::arg("cv_folds") = kTraining.cv_folds, py::arg("cv_fraction") = kTraining.cv_fraction, py::arg("space") = "cartesian",
      "phri-mp train: pHRIP over trial manifests (each trial's robot log one demonstration), the variances by cv_folds-fold "
      "cross-validation unless cv_folds is 0; writes the model file (.json) atomically. space: cartesian (grip point and force in 3-D), "
      "planar, joints (pHRIP-q) or joints-planar.");
  m.def(
      "infer_trial_intent",
      [](const std::string& model_file, const std::string& manifest, double fraction, const std::string& method) {
        const phri::PhripModelFile model = phri::ReadPhripModel(model_file);
        const trial::TrialInteraction interaction = trial::ReadTrialInteraction(trial::ReadTrialManifest(manifest));
        trial::TrialIntent r;
        {
          py::gil_scoped_release release;
          const phri::Phrip built(model.demonstrations, model.options);
          r = trial::InferTrialIntent(built, model, interaction, fraction, trial::ParseIntentMethod(method));
        }
        return py::dict(py::arg("trajectory") = r.trajectory, py::arg("path") = r.path, py::arg("observed") = r.observed, py::arg("phase") = r.phase, py::arg("from") = r.from,
                        py::arg("scored") = r.scored, py::arg("rmse") = r.rmse, py::arg("dtw") = r.dtw, py::arg("endpoint_error") = r.endpoint_error,
                        py::arg("prior_rmse") = r.prior_rmse, py::arg("prior_dtw") = r.prior_dtw);
      },
      py::arg("model"), py::arg("trial"), py::arg("fraction") = 0.3, py::arg("method") = "force",
      "phri-mp infer: the model sees the first `fraction` of the trial's movement and generates the rest: `trajectory` in the model's "
      "positions (grip point, or joint angles for a joint-space model), `path` its grip point in the robot's world; scored against the "
      "trial's own continuation (m) unless all of it was observed. method: force, trajectory or force-trajectory.");
  m.def(
      "simulate_trial",
      [](const std::string& model, const std::string& robot, const std::string& handle, const std::string& output, double distance, double width,
         double direction, double marker_noise, double grip, double admittance_gain, double fitts_a, double fitts_b, const std::vector<double>& home,
         unsigned seed, bool firm_grip, const std::string& arm_model, const std::string& participant, double elevation) {
        if (arm_model != "thesis" && arm_model != "as-given") throw std::invalid_argument("arm_model must be 'thesis' or 'as-given', not '" + arm_model + "'");
        trial::TrialSpec s;
        s.arm_model = model;
        s.robot_model = robot;
        s.handle = handle;
        s.output = output;
        s.distance = distance;
        s.width = width;
        s.direction = direction;
        s.elevation = elevation;
        s.marker_noise = marker_noise;
        s.grip_level = grip;
        s.admittance_gain = admittance_gain;
        s.fitts_a = fitts_a;
        s.fitts_b = fitts_b;
        s.home = home;
        s.seed = seed;
        s.firm_grip = firm_grip;
        s.participant = participant;
        if (arm_model == "as-given") s.arm_edits = trial::TrialArmEdits{};
        py::gil_scoped_release release;
        return trial::SimulateTrial(s);
      },
      py::arg("model"), py::arg("robot"), py::arg("handle"), py::arg("output"), py::arg("distance") = kSpec.distance, py::arg("width") = kSpec.width,
      py::arg("direction") = kSpec.direction, py::arg("marker_noise") = kSpec.marker_noise, py::arg("grip") = kSpec.grip_level,
      py::arg("admittance_gain") = kSpec.admittance_gain, py::arg("fitts_a") = kSpec.fitts_a, py::arg("fitts_b") = kSpec.fitts_b, py::arg("home") = kSpec.home,
      py::arg("seed") = kSpec.seed, py::arg("firm_grip") = kSpec.firm_grip, py::arg("arm_model") = "thesis", py::arg("participant") = "",
      py::arg("elevation") = kSpec.elevation,
      "phri-sim: simulates a coupled arm/robot Fitts reach with known truth and writes it (trial.json and its data files) into `output`; "
      "participant: a truth.json from simulate_grip_session (the FDP/EDC sEMG and grip force on that participant); elevation: the reach's angle "
      "above the horizontal plane, deg. Returns the one-line summary.");
  py::class_<trial::TrialAnalysis>(m, "TrialAnalysis", "What msk-trial computes for one trial: its tables, the report and its checks.")
      .def_readonly("hand_body", &trial::TrialAnalysis::hand_body)
      .def_readonly("hand_load", &trial::TrialAnalysis::hand_load)
      .def_readonly("coordinates", &trial::TrialAnalysis::coordinates, "IK, degrees")
      .def_readonly("generalized_forces", &trial::TrialAnalysis::generalized_forces)
      .def_readonly("activations", &trial::TrialAnalysis::activations, "static optimisation")
      .def_readonly("emg_envelopes", &trial::TrialAnalysis::emg_envelopes, "empty without EMG")
      .def_readonly("intent", &trial::TrialAnalysis::intent, "empty without an intent model")
      .def_readonly("report", &trial::TrialAnalysis::report, "Markdown")
      .def_readonly("checks", &trial::TrialAnalysis::checks, "(passed, what) per acceptance check")
      .def_readonly("ik_failed", &trial::TrialAnalysis::ik_failed)
      .def_readonly("so_failed", &trial::TrialAnalysis::so_failed)
      .def("write", &trial::WriteTrialAnalysis, py::arg("folder"), "Writes what msk-trial writes into `folder` (all files or none); returns the report's path.");
  m.def(
      "run_trial",
      [](const std::string& manifest, const std::string& lowpass, bool free_thorax, bool handle_constraint, double handle_weight,
         const std::string& intent_model, const std::string& intent_method, double intent_fraction, const std::string& grip_calibration,
         const std::string& grip_source) {
        if (grip_source != "emg" && grip_source != "force") throw std::invalid_argument("grip_source must be 'emg' or 'force', not '" + grip_source + "'");
        trial::TrialAnalysisOptions o;
        o.grip_calibration = grip_calibration;
        o.grip_source = grip_source;
        o.lowpass = lowpass;
        o.free_thorax = free_thorax;
        o.handle_constraint = handle_constraint;
        o.handle_weight = handle_weight;
        o.intent_model = intent_model;
        o.intent_method = intent_method;
        o.intent_fraction = intent_fraction;
        py::gil_scoped_release release;
        return trial::AnalyseTrial(manifest, o);
      },
      py::arg("manifest"), py::arg("lowpass") = "2", py::arg("free_thorax") = false, py::arg("handle_constraint") = true, py::arg("handle_weight") = 100.0,
      py::arg("intent_model") = "", py::arg("intent_method") = "force", py::arg("intent_fraction") = 0.3, py::arg("grip_calibration") = "",
      py::arg("grip_source") = "emg",
      "msk-trial: robot FK → handle → hand load, IK with the handle constraint, ID, FDP/EDC per frame from the participant's grip "
      "calibration (grip_model.json from calibrate_grip; grip_source emg or force), SO with them held, EMG, intent (docs/coupled_trial.md).");
  const trial::GripSessionSpec kSession;
  m.def(
      "simulate_grip_session",
      [](const std::string& output, const std::string& participant, unsigned seed, double fatigue, int outliers, double duration, double cue, double hold) {
        if (!(outliers >= 0 && outliers <= 8)) throw std::invalid_argument("outliers must be in [0, 8]");
        if (!(fatigue >= 0 && fatigue <= 0.5)) throw std::invalid_argument("fatigue must be in [0, 0.5]");
        if (cue + hold > duration - 0.5) throw std::invalid_argument("cue + hold must end at least 0.5 s before duration");
        trial::GripSessionSpec g;
        g.participant = participant;
        g.seed = seed;
        g.fatigue = fatigue;
        g.outliers = outliers;
        g.duration = duration;
        g.cue = cue;
        g.hold = hold;
        py::gil_scoped_release release;
        const trial::SimulatedGripSession sim = trial::SimulateGripSession(g);
        trial::WriteGripSession(sim, output);
        return static_cast<int>(sim.session.trials.size());
      },
      py::arg("output"), py::arg("participant") = kSession.participant, py::arg("seed") = kSession.seed, py::arg("fatigue") = kSession.fatigue,
      py::arg("outliers") = kSession.outliers, py::arg("duration") = kSession.duration, py::arg("cue") = kSession.cue, py::arg("hold") = kSession.hold,
      "phri-sim grip-session: a grip calibration session with known truth (12 isometric, 6 exercise trials) written to `output` "
      "(session.json, the trials' sEMG and grip force, truth.json); returns the number of trials.");
  m.def(
      "evaluate_intent_model",
      [](const std::string& model, const std::vector<std::string>& trials, const std::vector<double>& fractions, const std::string& output) {
        for (double f : fractions)
          if (!(f >= 0.05 && f <= 0.95)) throw std::invalid_argument("fractions must lie in [0.05, 0.95]");
        py::gil_scoped_release release;
        const trial::IntentModelEvaluation e = trial::EvaluateIntentModel(model, trials, fractions);
        if (!output.empty()) trial::WriteIntentModelEvaluation(e, output);
        py::gil_scoped_acquire acquire;
        return py::dict(py::arg("trials_csv") = e.trials_csv, py::arg("summary_md") = e.summary_md, py::arg("trials") = e.trials);
      },
      py::arg("model"), py::arg("trials"), py::arg("fractions") = std::vector<double>{0.1, 0.2, 0.3, 0.5}, py::arg("output") = "",
      "phri-mp eval: a pHRIP model over test trials (manifests), RMSE and DTW per method and observed fraction; the CSV and Markdown "
      "phri-mp eval writes, written into `output` when given.");
  m.def(
      "read_fitts_trial",
      [](const std::string& manifest) {
        const trial::FittsTrial t = trial::ReadFittsTrial(manifest);
        return py::dict(py::arg("participant") = t.participant, py::arg("distance") = t.distance, py::arg("width") = t.width,
                        py::arg("start") = t.start, py::arg("end") = t.end, py::arg("movement_time") = t.movement_time());
      },
      py::arg("manifest"),
      "phri-assess fitts --manifests, one trial: the participant, D and W (m) from the manifest's conditions, and the movement "
      "(robot clock, the grip point faster than 2.5 cm/s); fit them with phri.fit_fitts_law.");
}

}  // namespace bindings
