#include "intent_commands.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "base/io/atomic_file.hpp"
#include "base/io/storage_file.hpp"
#include "trial/intent.hpp"
#include "trial/intent_model_evaluation.hpp"
#include "trial/intent_training.hpp"
#include "trial/interaction.hpp"
#include "trial/manifest.hpp"

void AddTrainOptions(CLI::App& sub, TrainArgs& a) {
  sub.add_option("--trials", a.trials, "Demonstrations: trial manifests (robot_joints.sto 100 Hz + wrench.sto 125 Hz each), at least 2")
      ->required()
      ->delimiter(',');
  sub.add_option("--basis", a.options.basis, "DMP basis functions per DoF")->check(CLI::Range(2, 200))->capture_default_str();
  sub.add_option("--force-samples", a.options.force_samples, "z: samples per force DoF in θ")->check(CLI::Range(2, 2000))->capture_default_str();
  sub.add_option("--ridge", a.options.ridge, "Added to Σ_θ's diagonal")->check(CLI::PositiveNumber)->capture_default_str();
  sub.add_option("--force-variance", a.options.force_variance, "Observation noise σ² of the forces, N²")->check(CLI::PositiveNumber)->capture_default_str();
  sub.add_option("--trajectory-variance", a.options.trajectory_variance, "Observation noise σ² of the positions, m²")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--cv-folds", a.options.cv_folds, "Choose both variances by k-fold cross-validation over the demonstrations (0: use the values given)")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  sub.add_option("--cv-fraction", a.options.cv_fraction, "Observed fraction the cross-validation scores")->check(CLI::Range(0.05, 0.95))->capture_default_str();
  sub.add_option("--space", a.space,
                 "What the model learns: cartesian (the grip point x, y, z and force fx, fy, fz), planar (x, y and fx, fy), joints (pHRIP-q: "
                 "the robot's joint angles and the 3-D force, scored through forward kinematics) or joints-planar (joints, fx, fy, scored in x, y)")
      ->check(CLI::IsMember({"cartesian", "planar", "joints", "joints-planar"}))
      ->capture_default_str();
  sub.add_option("-o,--output", a.output, "Model file (.json)")->required();
}

int RunTrain(const cli::Tool& tool, const TrainArgs& a) {
  if (a.trials.size() < 2) throw std::invalid_argument("--trials needs at least 2 trial manifests");
  trial::IntentTrainingOptions options = a.options;
  options.space = trial::ParseIntentSpace(a.space);
  const phri::PhripModelFile m = trial::TrainIntentModel(a.trials, options);
  std::string chosen;
  if (a.options.cv_folds > 0) {
    std::ostringstream c;
    c << "; σ² by " << a.options.cv_folds << "-fold cross-validation: forces " << m.force_variance << " N², positions " << m.trajectory_variance << " m²";
    chosen = c.str();
  }
  base::WriteFileAtomically(a.output, [&](std::ostream& o) { phri::WritePhripModel(o, m); });
  const int parameters = static_cast<int>(phri::Phrip(m.demonstrations, m.options).prior().mean.size());
  tool.Info("trained pHRIP (" + a.space + ") on " + std::to_string(m.demonstrations.size()) + " demonstrations (θ of " + std::to_string(parameters) + " parameters)" + chosen +
            "; wrote " + a.output);
  return cli::kExitOk;
}

void AddInferOptions(CLI::App& sub, InferArgs& a) {
  sub.add_option("--model", a.model, "pHRIP model (.json from phri-mp train)")->required();
  sub.add_option("--trial", a.trial, "The trial (manifest) whose movement's first part is observed")->required();
  sub.add_option("--fraction", a.fraction, "Fraction of the movement observed; 1: the trial is a partial observation, all observed, nothing scored")
      ->check(CLI::Range(0.05, 1.0))
      ->capture_default_str();
  sub.add_option("--method", a.method, "force (pHRIP), trajectory (IP) or force-trajectory (pHRIP with both)")
      ->check(CLI::IsMember({"force", "trajectory", "force-trajectory"}))
      ->capture_default_str();
  sub.add_option("--samples", a.samples, "Also draw this many trajectories from the posterior: their mean and 95 % band in the output")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub.add_option("--seed", a.seed, "Seed of the posterior samples")->capture_default_str();
  sub.add_option("-o,--output", a.output,
                 "Generated trajectory (.sto: time, [joint angles of a joint-space model,] the grip point x, y[, z] in the robot's world; with --samples "
                 "also x_mean … z_upper)")
      ->required();
}

int RunInfer(const cli::Tool& tool, const InferArgs& a) {
  cli::RefuseOverwrite(a.output, {a.model, a.trial});
  const phri::PhripModelFile model = phri::ReadPhripModel(a.model);
  const phri::Phrip built(model.demonstrations, model.options);
  const trial::TrialInteraction trial = trial::ReadTrialInteraction(trial::ReadTrialManifest(a.trial));
  const trial::TrialIntent r = trial::InferTrialIntent(built, model, trial, a.fraction, trial::ParseIntentMethod(a.method), a.samples, a.seed);
  const base::Table t = trial::TrialIntentTable(r, trial.time[0], model.options.dmp.rate, static_cast<int>(trial.time.size()));
  base::WriteFileAtomically(a.output, [&](std::ostream& o) { base::WriteStorage(o, t); });
  std::ostringstream msg;
  if (r.scored)
    msg << a.method << ": continuation RMSE " << 1e3 * r.rmse << " mm against the trial's own (prior mean " << 1e3 * r.prior_rmse
        << " mm), endpoint " << 1e3 * r.endpoint_error << " mm off; wrote " << a.output;
  else
    msg << a.method << ": observed all " << r.observed << " movement samples, phase " << r.phase << " (nothing left to score); wrote " << a.output;
  tool.Info(msg.str());
  return cli::kExitOk;
}

void AddEvalOptions(CLI::App& sub, EvalArgs& a) {
  sub.add_option("--model", a.model, "pHRIP model (.json from phri-mp train)")->required();
  sub.add_option("--trials", a.trials, "Test trials (manifests)")->required()->delimiter(',');
  sub.add_option("--fractions", a.fractions, "Observed fractions of the movement")->delimiter(',')->check(CLI::Range(0.05, 0.95))->capture_default_str();
  sub.add_option("-o,--output", a.output, "Output folder: intent_eval_trials.csv (per trial) and intent_eval.md (mean ± std per method and fraction)")
      ->required();
}

int RunEval(const cli::Tool& tool, const EvalArgs& a) {
  const trial::IntentModelEvaluation e = trial::EvaluateIntentModel(a.model, a.trials, a.fractions);
  trial::WriteIntentModelEvaluation(e, a.output);
  tool.Info("evaluated " + std::to_string(e.trials) + " trials x " + std::to_string(a.fractions.size()) + " fractions; wrote " + a.output);
  return cli::kExitOk;
}
