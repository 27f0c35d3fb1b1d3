#include "trial/intent.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "phri/mp/intent_evaluation.hpp"

namespace trial {

TrialIntent InferTrialIntent(const phri::Phrip& model, const phri::PhripModelFile& file, const TrialInteraction& trial, double fraction,
                             phri::PhripObservation what, int samples, std::uint64_t seed) {
  if (!(fraction > 0 && fraction <= 1)) throw std::invalid_argument("the observed fraction must lie in (0, 1]");
  if (file.position_labels.size() != 2 || file.force_labels.size() != 2)
    throw std::invalid_argument("the intent model must have 2 position and 2 force DoF (the handle's plane), not " +
                                std::to_string(file.position_labels.size()) + " and " + std::to_string(file.force_labels.size()));
  const auto N = static_cast<int>(trial.position.rows());
  TrialIntent out;
  out.scored = fraction < 1;
  out.observed = out.scored ? std::clamp(static_cast<int>(std::lround(fraction * N)), 3, N - 2) : N;
  const Eigen::MatrixXd pos = trial.position.topRows(out.observed), frc = trial.force.topRows(out.observed);
  const double variance = what == phri::PhripObservation::kTrajectoryOnly ? file.trajectory_variance : file.force_variance;
  Eigen::MatrixXd covariance;
  const phri::PhripInference inf = model.Infer(pos, frc, file.reference, what, variance, file.trajectory_variance, nullptr, samples > 0 ? &covariance : nullptr);
  out.from = inf.ContinuationStart();  // as in the intent evaluation
  out.phase = inf.phase;
  out.trajectory = inf.trajectory;
  if (samples > 0) {
    const phri::TrajectoryBand band = phri::BandOf(model.SampleTrajectories(inf, covariance, pos, samples, seed));
    out.samples = samples;
    out.sample_mean = band.mean;
    out.lower = band.lower;
    out.upper = band.upper;
  }
  if (!out.scored) return out;
  // Scored as the evaluation scores a generated trial, the truth being the measured path.
  const phri::IntentTrial scored{0, trial.position, trial.position, trial.force};
  const phri::IntentScore s = phri::ScoreContinuation(phri::IntentTask::kTwoTargets, scored, inf.trajectory, out.from, out.observed);
  out.rmse = s.rmse;
  out.dtw = s.dtw;
  out.endpoint_error = s.endpoint_error.norm();
  // The prior mean: forces observed with an enormous variance condition nothing.
  const phri::PhripInference prior = model.Infer(pos, frc, file.reference, phri::PhripObservation::kForceOnly, 1e12);
  const phri::IntentScore ps = phri::ScoreContinuation(phri::IntentTask::kTwoTargets, scored, prior.trajectory, prior.ContinuationStart(), out.observed);
  out.prior_rmse = ps.rmse;
  out.prior_dtw = ps.dtw;
  return out;
}

msk::Table TrialIntentTable(const TrialIntent& r, double start_time, double rate, int movement_samples) {
  msk::Table t;
  t.name = "pHRIP intent";
  t.labels = {"x", "y"};
  const double dt = 1 / rate;
  const Eigen::Index n = r.trajectory.rows();
  t.time = Eigen::VectorXd::LinSpaced(n, start_time, start_time + dt * static_cast<double>(n - 1));
  t.values = r.trajectory;
  if (r.samples > 0) {
    t.labels.insert(t.labels.end(), {"x_mean", "y_mean", "x_lower", "y_lower", "x_upper", "y_upper"});
    t.values.conservativeResize(n, 8);
    t.values.middleCols(2, 2) = r.sample_mean;
    t.values.middleCols(4, 2) = r.lower;
    t.values.middleCols(6, 2) = r.upper;
  }
  std::ostringstream c;
  c << "the handle's grip point in the robot's world, m; observed " << r.observed << " of " << movement_samples << " movement samples; phase " << r.phase
    << "; continuation from sample " << r.from;
  if (r.samples > 0) c << "; " << r.samples << " posterior samples: their mean and central 95 % band";
  t.comments.push_back(c.str());
  return t;
}

}  // namespace trial
