#include "trial/intent_training.hpp"

#include <limits>
#include <memory>
#include <stdexcept>

#include "phri/mp/phase_reference.hpp"
#include "trial/intent.hpp"
#include "trial/interaction.hpp"
#include "trial/manifest.hpp"

namespace trial {
namespace {

// Fold f of k-fold cross-validation: a model of every demonstration but each k-th from f, and
// the held-out trials with their phase references (built once, for every candidate σ²).
struct Fold {
  phri::PhripModelFile train;
  std::unique_ptr<phri::Phrip> model;
  std::vector<const TrialInteraction*> held;
  std::vector<Eigen::MatrixXd> references;
};

std::vector<Fold> MakeFolds(const phri::PhripModelFile& all, const std::vector<TrialInteraction>& trials, int folds) {
  std::vector<Fold> out(static_cast<size_t>(folds));
  for (int f = 0; f < folds; ++f) {
    Fold& fold = out[static_cast<size_t>(f)];
    fold.train = all;
    fold.train.demonstrations.clear();
    for (size_t k = 0; k < all.demonstrations.size(); ++k)
      (static_cast<int>(k % static_cast<size_t>(folds)) == f ? fold.held.push_back(&trials[k]) : fold.train.demonstrations.push_back(all.demonstrations[k]));
    fold.train.reference = phri::PhaseReference(fold.train.demonstrations);
    fold.model = std::make_unique<phri::Phrip>(fold.train.demonstrations, fold.train.options);
    for (const TrialInteraction* t : fold.held) fold.references.push_back(IntentPhaseReference(fold.train, *t));
  }
  return out;
}

// The candidate σ² with the lowest mean continuation RMSE when each fold's held-out trials are
// inferred, at `fraction` observed, by the fold's model.
double CrossValidatedVariance(std::vector<Fold>& folds, double fraction, phri::PhripObservation what, const std::vector<double>& candidates) {
  double best = candidates.front(), best_rmse = std::numeric_limits<double>::infinity();
  for (const double v : candidates) {
    double sum = 0;
    int count = 0;
    for (Fold& fold : folds) {
      (what == phri::PhripObservation::kForceOnly ? fold.train.force_variance : fold.train.trajectory_variance) = v;
      for (size_t k = 0; k < fold.held.size(); ++k) {
        sum += InferTrialIntent(*fold.model, fold.train, *fold.held[k], fraction, what, 0, 1, &fold.references[k]).rmse;
        ++count;
      }
    }
    if (sum / count < best_rmse) best_rmse = sum / count, best = v;
  }
  return best;
}

}  // namespace

phri::PhripObservation ParseIntentMethod(const std::string& method) {
  if (method == "force") return phri::PhripObservation::kForceOnly;
  if (method == "trajectory") return phri::PhripObservation::kTrajectoryOnly;
  if (method == "force-trajectory") return phri::PhripObservation::kForceAndTrajectory;
  throw std::invalid_argument("intent method '" + method + "': use force, trajectory or force-trajectory");
}

phri::PhripModelFile TrainIntentModel(const std::vector<std::string>& manifests, const IntentTrainingOptions& o) {
  if (manifests.size() < 2) throw std::invalid_argument("training needs at least 2 trial manifests");
  phri::PhripModelFile m;
  m.options.dmp.num_basis = o.basis;
  m.options.force_samples = o.force_samples;
  m.options.ridge = o.ridge;
  m.force_variance = o.force_variance;
  m.trajectory_variance = o.trajectory_variance;
  std::vector<TrialInteraction> trials;
  for (const std::string& path : manifests) {
    const TrialManifest man = ReadTrialManifest(path);
    m.options.dmp.rate = man.robot_rate;
    trials.push_back(ReadTrialInteraction(man));
    if (o.space.joints && trials.back().robot->num_joints() != trials.front().robot->num_joints())
      throw std::invalid_argument(path + ": a joint-space model needs one robot; this trial's has " + std::to_string(trials.back().robot->num_joints()) +
                                  " joints, the first's " + std::to_string(trials.front().robot->num_joints()));
    m.demonstrations.push_back(Demonstration(trials.back(), o.space));
    m.demonstration_names.push_back(path);
  }
  SpaceLabels(o.space, *trials.front().robot, m.position_labels, m.force_labels);
  m.reference = phri::PhaseReference(m.demonstrations);
  const phri::Phrip check(m.demonstrations, m.options);  // fails here, not at inference, on bad demonstrations
  if (o.cv_folds > 0) {
    if (m.demonstrations.size() < 2 * static_cast<size_t>(o.cv_folds))
      throw std::invalid_argument(std::to_string(o.cv_folds) + "-fold cross-validation needs at least " + std::to_string(2 * o.cv_folds) +
                                  " demonstrations, got " + std::to_string(m.demonstrations.size()) + " (0 folds uses the variances given)");
    std::vector<Fold> folds = MakeFolds(m, trials, o.cv_folds);
    m.force_variance = CrossValidatedVariance(folds, o.cv_fraction, phri::PhripObservation::kForceOnly, {0.01, 0.03, 0.1, 0.3, 1, 3, 10});
    for (Fold& fold : folds) fold.train.force_variance = m.force_variance;  // as the model will have it (the search left the last candidate)
    m.trajectory_variance =
        CrossValidatedVariance(folds, o.cv_fraction, phri::PhripObservation::kTrajectoryOnly, {1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4});
  }
  return m;
}

}  // namespace trial
