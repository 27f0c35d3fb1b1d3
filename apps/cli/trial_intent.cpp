#include "cli/trial_intent.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "phri/mp/intent_evaluation.hpp"

namespace cli {

TrialIntent InferTrialIntent(const phri::PhripModelFile& file, const TrialInteraction& trial, double fraction, phri::PhripObservation what) {
  if (!(fraction > 0 && fraction < 1)) throw std::invalid_argument("the observed fraction must lie in (0, 1)");
  if (file.position_labels.size() != 2 || file.force_labels.size() != 2)
    throw std::invalid_argument("the intent model must have 2 position and 2 force DoF (the handle's plane), not " +
                                std::to_string(file.position_labels.size()) + " and " + std::to_string(file.force_labels.size()));
  const phri::Phrip model(file.demonstrations, file.options);
  const auto N = static_cast<int>(trial.position.rows());
  TrialIntent out;
  out.observed = std::clamp(static_cast<int>(std::lround(fraction * N)), 3, N - 2);
  const Eigen::MatrixXd pos = trial.position.topRows(out.observed), frc = trial.force.topRows(out.observed);
  // The trial scored as the evaluation scores a generated one (its truth: the measured path).
  const phri::IntentTrial scored{0, trial.position, trial.position, trial.force};
  auto score = [&](const phri::PhripInference& inf, int& from) {
    const int n = static_cast<int>(inf.trajectory.rows());
    from = std::clamp(static_cast<int>(std::lround(inf.phase * n)), 2, n - 1);
    return phri::ScoreContinuation(phri::IntentTask::kTwoTargets, scored, inf.trajectory, from, out.observed);
  };
  const phri::PhripInference inf = model.Infer(pos, frc, file.reference, what, what == phri::PhripObservation::kTrajectoryOnly ? file.trajectory_variance : file.force_variance,
                                               file.trajectory_variance);
  const phri::IntentScore s = score(inf, out.from);
  out.phase = inf.phase;
  out.trajectory = inf.trajectory;
  out.rmse = s.rmse;
  out.endpoint_error = s.endpoint_error.norm();
  // The prior mean: forces observed with an enormous variance condition nothing.
  int unused = 0;
  out.prior_rmse = score(model.Infer(pos, frc, file.reference, phri::PhripObservation::kForceOnly, 1e12), unused).rmse;
  return out;
}

}  // namespace cli
