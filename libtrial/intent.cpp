#include "trial/intent.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "phri/align/dtw.hpp"
#include "phri/mp/intent_evaluation.hpp"
#include "phri/mp/phase_reference.hpp"

namespace trial {

Eigen::MatrixXd IntentPhaseReference(const phri::PhripModelFile& file, const TrialInteraction& trial) {
  const IntentSpace space = SpaceOf(file.position_labels, file.force_labels);
  if (!space.joints) return file.reference;
  // pHRIP-q's phase: the observed grip point aligned to the demonstrations' mean grip path.
  // Aligning the joint angles themselves weighs the joints that separate the targets as much
  // as those that carry the reach along (phase 0.18 for 0.29 on a 135° reach at 30 %).
  std::vector<phri::PhripDemonstration> grip_demos;
  for (const phri::PhripDemonstration& d : file.demonstrations)
    grip_demos.push_back({trial.GripPath(d.positions).leftCols(static_cast<Eigen::Index>(file.force_labels.size())), d.forces});
  return phri::PhaseReference(grip_demos);
}

TrialIntent InferTrialIntent(const phri::Phrip& model, const phri::PhripModelFile& file, const TrialInteraction& trial, double fraction,
                             phri::PhripObservation what, int samples, std::uint64_t seed, const Eigen::MatrixXd* phase_reference) {
  if (!(fraction > 0 && fraction <= 1)) throw std::invalid_argument("the observed fraction must lie in (0, 1]");
  const IntentSpace space = SpaceOf(file.position_labels, file.force_labels);
  if (space.joints) {
    if (!trial.robot || static_cast<int>(file.position_labels.size()) != trial.robot->num_joints())
      throw std::invalid_argument("the intent model is in the joint space of a " + std::to_string(file.position_labels.size()) +
                                  "-joint robot; the trial's robot has " + std::to_string(trial.robot ? trial.robot->num_joints() : 0));
    for (int j = 0; j < trial.robot->num_joints(); ++j)
      if (trial.robot->joints[static_cast<size_t>(j)].name != file.position_labels[static_cast<size_t>(j)])
        throw std::invalid_argument("the intent model's joint " + std::to_string(j + 1) + " is '" + file.position_labels[static_cast<size_t>(j)] +
                                    "', the trial robot's '" + trial.robot->joints[static_cast<size_t>(j)].name + "'");
  }
  const Eigen::Index dims = static_cast<Eigen::Index>(file.force_labels.size());
  // The grip point of a generated trajectory, in the scored DoF.
  auto grip = [&](const Eigen::MatrixXd& generated) -> Eigen::MatrixXd {
    return space.joints ? Eigen::MatrixXd(trial.GripPath(generated).leftCols(dims)) : generated;
  };
  const phri::PhripDemonstration seen = Demonstration(trial, space);
  const auto N = static_cast<int>(seen.positions.rows());
  TrialIntent out;
  out.labels = file.position_labels;
  out.scored = fraction < 1;
  out.observed = out.scored ? std::clamp(static_cast<int>(std::lround(fraction * N)), 3, N - 2) : N;
  const Eigen::MatrixXd pos = seen.positions.topRows(out.observed), frc = seen.forces.topRows(out.observed);
  const double variance = what == phri::PhripObservation::kTrajectoryOnly ? file.trajectory_variance : file.force_variance;
  Eigen::MatrixXd covariance;
  Eigen::MatrixXd* cov = samples > 0 ? &covariance : nullptr;
  // eq 4.7 in the model's phase space (IntentPhaseReference).
  const Eigen::MatrixXd own_reference = phase_reference ? Eigen::MatrixXd() : IntentPhaseReference(file, trial);
  const Eigen::MatrixXd& reference = phase_reference ? *phase_reference : own_reference;
  const std::vector<int> phase_index = phri::OpenEndAlignment(space.joints ? grip(pos) : pos, reference);
  const int reference_rows = static_cast<int>(reference.rows());
  const phri::PhripInference inf = model.InferAtPhase(pos, frc, phase_index, reference_rows, what, variance, file.trajectory_variance, nullptr, cov);
  out.from = inf.ContinuationStart();  // as in the intent evaluation
  out.phase = inf.phase;
  out.trajectory = inf.trajectory;
  out.path = grip(inf.trajectory);
  if (samples > 0) {
    std::vector<Eigen::MatrixXd> paths = model.SampleTrajectories(inf, covariance, pos, samples, seed);
    for (Eigen::MatrixXd& p : paths) p = grip(p);
    const phri::TrajectoryBand band = phri::BandOf(paths);
    out.samples = samples;
    out.sample_mean = band.mean;
    out.lower = band.lower;
    out.upper = band.upper;
  }
  if (!out.scored) return out;
  // Scored as the evaluation scores a generated trial: against the truth where the manifest
  // gives one, else the measured path.
  const Eigen::MatrixXd truth = (trial.truth.size() ? trial.truth : trial.position).leftCols(dims);
  const phri::IntentTrial scored{0, truth, truth, seen.forces};
  const phri::IntentScore s = phri::ScoreContinuation(phri::IntentTask::kTwoTargets, scored, out.path, out.from, out.observed);
  out.rmse = s.rmse;
  out.dtw = s.dtw;
  out.endpoint_error = s.endpoint_error.norm();
  // The prior mean: forces observed with an enormous variance condition nothing.
  const phri::PhripInference prior = model.InferAtPhase(pos, frc, phase_index, reference_rows, phri::PhripObservation::kForceOnly, 1e12);
  const phri::IntentScore ps = phri::ScoreContinuation(phri::IntentTask::kTwoTargets, scored, grip(prior.trajectory), prior.ContinuationStart(), out.observed);
  out.prior_rmse = ps.rmse;
  out.prior_dtw = ps.dtw;
  return out;
}

msk::Table TrialIntentTable(const TrialIntent& r, double start_time, double rate, int movement_samples) {
  msk::Table t;
  t.name = "pHRIP intent";
  const std::vector<std::string> xyz{"x", "y", "z"};
  const Eigen::Index dims = r.path.cols();
  const bool joints = !r.labels.empty() && r.labels[0] != "x";  // a joint-space model's labels are joint names
  const Eigen::Index nj = joints ? r.trajectory.cols() : 0;
  if (joints) t.labels = r.labels;
  for (Eigen::Index d = 0; d < dims; ++d) t.labels.push_back(xyz[static_cast<size_t>(d)]);
  const Eigen::Index n = r.path.rows();
  const double dt = 1 / rate;
  t.time = Eigen::VectorXd::LinSpaced(n, start_time, start_time + dt * static_cast<double>(n - 1));
  t.values.resize(n, nj + dims * (r.samples > 0 ? 4 : 1));
  if (joints) t.values.leftCols(nj) = r.trajectory;
  t.values.middleCols(nj, dims) = r.path;
  if (r.samples > 0) {
    const char* suffix[] = {"_mean", "_lower", "_upper"};
    const Eigen::MatrixXd* band[] = {&r.sample_mean, &r.lower, &r.upper};
    for (int b = 0; b < 3; ++b) {
      for (Eigen::Index d = 0; d < dims; ++d) t.labels.push_back(xyz[static_cast<size_t>(d)] + suffix[b]);
      t.values.middleCols(nj + dims * (b + 1), dims) = *band[b];
    }
  }
  std::ostringstream c;
  c << (joints ? "joint angles (rad) and their grip point" : "the handle's grip point") << " in the robot's world, m; observed " << r.observed << " of "
    << movement_samples << " movement samples; phase " << r.phase << "; continuation from sample " << r.from;
  if (r.samples > 0) c << "; " << r.samples << " posterior samples: their grip points' mean and central 95 % band";
  t.comments.push_back(c.str());
  return t;
}

}  // namespace trial
