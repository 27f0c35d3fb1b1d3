// Posterior sampling of pHRIP (issue 28): trajectories drawn from p(θ | observation) and their
// 95 % band, checked for calibration on generated two-target trials: the band should contain
// the true continuation about as often as it claims.

#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>
#include <random>

#include "phri/mp/intent_evaluation.hpp"
#include "phri/mp/intent_trials.hpp"
#include "phri/mp/phase_reference.hpp"
#include "phri/mp/phrip.hpp"


TEST_CASE("phrip sampling: the band of samples from the posterior is its mean ± 1.96 σ when the posterior is Gaussian in the output") {
  std::mt19937_64 rng(11);
  phri::HandlePhysics physics;
  std::vector<phri::PhripDemonstration> demos;
  for (int label = 0; label < 2; ++label)
    for (const phri::IntentTrial& t : phri::GenerateIntentTrials(phri::IntentTask::kTwoTargets, label, 20, physics, rng))
      demos.push_back({t.positions, t.forces});
  phri::PhripOptions o;
  o.dmp.num_basis = 10;
  const phri::Phrip model(demos, o);
  const Eigen::MatrixXd reference = phri::PhaseReference(demos);
  const phri::IntentTrial t = phri::GenerateIntentTrials(phri::IntentTask::kTwoTargets, 0, 1, physics, rng)[0];
  const int v = static_cast<int>(0.3 * static_cast<double>(t.positions.rows()));
  Eigen::MatrixXd cov;
  const phri::PhripInference inf = model.Infer(t.positions.topRows(v), t.forces.topRows(v), reference, phri::PhripObservation::kForceOnly, 1.0, -1, nullptr, &cov);
  // The covariance is symmetric, positive semi-definite and smaller than the prior's.
  CHECK((cov - cov.transpose()).cwiseAbs().maxCoeff() < 1e-12 * cov.cwiseAbs().maxCoeff());
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov).eigenvalues().minCoeff() > -1e-9 * cov.diagonal().maxCoeff());
  CHECK(cov.trace() < model.prior().covariance.trace());
  // The rollout is affine in θ for a fixed observation and phase, so the samples' mean tends to
  // the mean rollout and their band to ±1.96 of the rollout's spread.
  const std::vector<Eigen::MatrixXd> s = model.SampleTrajectories(inf, cov, t.positions.topRows(v), 4000, 3);
  const phri::TrajectoryBand band = phri::BandOf(s);
  const Eigen::Index end = inf.trajectory.rows() - 1;
  CHECK((band.mean - inf.trajectory).cwiseAbs().maxCoeff() < 2e-3);
  Eigen::Vector2d sd = Eigen::Vector2d::Zero();
  for (const auto& m : s) sd += (m.row(end) - band.mean.row(end)).cwiseAbs2().transpose();
  sd = (sd / static_cast<double>(s.size())).cwiseSqrt();
  for (int d = 0; d < 2; ++d) {
    CHECK(band.upper(end, d) - band.mean(end, d) == Approx(1.96 * sd[d]).epsilon(0.08));
    CHECK(band.mean(end, d) - band.lower(end, d) == Approx(1.96 * sd[d]).epsilon(0.08));
  }
  // A goal given is known: its rows and columns are zero, and the samples' ends spread less.
  const Eigen::VectorXd goal = t.truth.row(t.truth.rows() - 1).transpose();
  Eigen::MatrixXd fixed_cov;
  const phri::PhripInference g = model.Infer(t.positions.topRows(v), t.forces.topRows(v), reference, phri::PhripObservation::kForceOnly, 1.0, -1, &goal, &fixed_cov);
  CHECK(fixed_cov.bottomRows(2).cwiseAbs().maxCoeff() == 0);
  const phri::TrajectoryBand fixed = phri::BandOf(model.SampleTrajectories(g, fixed_cov, t.positions.topRows(v), 400, 4));
  for (int d = 0; d < 2; ++d) CHECK(fixed.upper(end, d) - fixed.lower(end, d) < band.upper(end, d) - band.lower(end, d));
}

TEST_CASE("phrip sampling: with calibrated variances the 95 % band holds the true continuation at >= 90 % of 200 new trials' samples") {
  // The coverage table per method (phri::EvaluateBandCoverage, phri-mp coverage): 90
  // demonstrations, σ² calibrated on 40 trials, coverage measured on 200 others, 30 % observed.
  const std::vector<phri::CoverageRow> rows = phri::EvaluateBandCoverage(phri::CoverageOptions{});
  REQUIRE(rows.size() == 3);
  for (const phri::CoverageRow& r : rows) {
    const phri::BandCoverage& c = r.coverage;
    WARN(phri::to_string(r.method) << ": calibrated σ² forces " << r.force_variance << ", positions " << r.position_variance << ", coverage " << c.coverage
                                   << " of " << c.points << " points, mean band width " << c.width << " m");
    CHECK(c.points == 200 * 50 * 2);
    CHECK(c.coverage >= 0.90);
    CHECK(c.width < 0.15);  // and not by a band as wide as the workspace (the targets are 0.2 m apart)
  }
}
