// The intent-inference protocol's pieces: the generated forces are the handle's physics, the
// scoring is zero for a perfect continuation, and a small evaluation is deterministic and has
// every method beat the prior mean once a third of the movement is seen.

#include "phri/mp/intent_evaluation.hpp"

#include "phri/io/urdf_file.hpp"
#include "support/paths.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <catch2/catch.hpp>
#include "support/worst.hpp"

TEST_CASE("intent trials: measured forces are m a + b v + bias, recovered by least squares from the true path, over the movement only") {
  phri::HandlePhysics ph;
  ph.force_noise = 0;
  ph.position_noise = 0;
  std::mt19937_64 rng(3);
  for (const phri::IntentTask task : {phri::IntentTask::kTwoTargets, phri::IntentTask::kObstacle}) {
    const auto trials = phri::GenerateIntentTrials(task, 1, 3, ph, rng);
    for (const phri::IntentTrial& t : trials) {
      const Eigen::Index n = t.truth.rows();
      // Interior central differences of the true path: O(dt²) from the exact derivatives the
      // sensor reads at 125 Hz and the spline that resamples them, so m and b to 0.5 %.
      const double dt = 1.0 / ph.rate;
      for (int axis = 0; axis < 2; ++axis) {
        Eigen::MatrixXd X(n - 4, 3);
        Eigen::VectorXd y(n - 4);
        for (Eigen::Index k = 2; k < n - 2; ++k) {
          const double v = (t.truth(k + 1, axis) - t.truth(k - 1, axis)) / (2 * dt);
          const double vp = (t.truth(k + 2, axis) - t.truth(k, axis)) / (2 * dt), vm = (t.truth(k, axis) - t.truth(k - 2, axis)) / (2 * dt);
          X.row(k - 2) << (vp - vm) / (2 * dt), v, 1.0;
          y[k - 2] = t.forces(k, axis);
        }
        const Eigen::Vector3d c = X.colPivHouseholderQr().solve(y);
        CHECK(c[0] == Approx(ph.mass).epsilon(5e-3));
        CHECK(c[1] == Approx(ph.damping).epsilon(5e-3));
      }
      CHECK((t.positions - t.truth).cwiseAbs().maxCoeff() == 0.0);
      // Cut at 2.5 cm/s: the first and last kept samples move at about that speed, the middle
      // much faster. A 1.2–1.6 s reach keeps most of its samples.
      const double dt_r = 1.0 / ph.rate;
      const double v_first = (t.truth.row(1) - t.truth.row(0)).norm() / dt_r, v_last = (t.truth.row(n - 1) - t.truth.row(n - 2)).norm() / dt_r;
      CHECK(v_first > 0.025);
      CHECK(v_first < 0.05);
      CHECK(v_last > 0.02);
      CHECK(v_last < 0.05);
      CHECK(t.truth.rows() >= 100);
    }
  }
  // Obstacle paths pass clear of the obstacle on their own side.
  const phri::Obstacle o;
  for (int label : {0, 1})
    for (const phri::IntentTrial& t : phri::GenerateIntentTrials(phri::IntentTask::kObstacle, label, 5, ph, rng)) {
      double clearance = 1;
      for (Eigen::Index k = 0; k < t.truth.rows(); ++k) clearance = std::min(clearance, (t.truth.row(k).transpose() - o.centre).norm());
      CHECK(clearance > o.radius + 0.02);
      const phri::IntentScore s = phri::ScoreContinuation(phri::IntentTask::kObstacle, t, t.truth, 40, 40);
      CHECK(s.rmse == 0.0);
      CHECK(s.dtw == 0.0);
      CHECK(s.correct_clear);
    }
}

TEST_CASE("intent evaluation: deterministic for a seed, cross-validated, every method better than the prior mean at 30 %") {
  phri::IntentEvaluationOptions o;
  o.train_per_label = 12;
  o.test_per_label = 4;
  o.observed_fractions = {0.3};
  o.force_variances = {0.1, 1};
  o.position_variances = {1e-7, 1e-5};
  o.seed = 5;
  const phri::IntentEvaluation a = phri::EvaluateIntent(phri::IntentTask::kTwoTargets, o), b = phri::EvaluateIntent(phri::IntentTask::kTwoTargets, o);
  REQUIRE(a.cells.size() == 6);  // four methods and two under the thesis' protocol
  const double prior = [&] {
    double s = 0;
    for (const auto& t : a.Cell(phri::IntentMethod::kPriorMean, 0.3).trials) s += t.rmse;
    return s;
  }();
  for (const phri::IntentMethod m : {phri::IntentMethod::kIp, phri::IntentMethod::kPhripForce, phri::IntentMethod::kPhripForceTrajectory}) {
    const phri::IntentCell& c = a.Cell(m, 0.3);
    INFO(phri::to_string(m));
    REQUIRE(c.trials.size() == 8);
    double s = 0;
    for (size_t k = 0; k < c.trials.size(); ++k) {
      s += c.trials[k].rmse;
      CHECK(c.trials[k].rmse == b.Cell(m, 0.3).trials[k].rmse);  // same seed, same numbers
    }
    CHECK(s < prior);
  }
  // The thesis' protocol (a same-target reference and its goal) is reported and, given the
  // target, beats the prior mean too.
  for (const phri::IntentMethod m : {phri::IntentMethod::kIpThesisProtocol, phri::IntentMethod::kPhripForceThesisProtocol}) {
    double s = 0;
    for (const auto& t : a.Cell(m, 0.3).trials) s += t.rmse;
    CHECK(s < prior);
  }
  CHECK(a.Cell(phri::IntentMethod::kIp, 0.3).cv_curve.size() == 2);
  CHECK(a.Cell(phri::IntentMethod::kPhripForce, 0.3).cv_curve.size() == 2);
  // Force + trajectory picks its own pair from the grid points next to the other two's choices.
  auto within_one_step = [](const std::vector<double>& grid, double chosen, double other) {
    const auto i = std::find(grid.begin(), grid.end(), chosen) - grid.begin(), j = std::find(grid.begin(), grid.end(), other) - grid.begin();
    return i < static_cast<long>(grid.size()) && j < static_cast<long>(grid.size()) && std::abs(i - j) <= 1;
  };
  CHECK(within_one_step(o.force_variances, a.Cell(phri::IntentMethod::kPhripForceTrajectory, 0.3).force_variance,
                        a.Cell(phri::IntentMethod::kPhripForce, 0.3).force_variance));
  CHECK(within_one_step(o.position_variances, a.Cell(phri::IntentMethod::kPhripForceTrajectory, 0.3).position_variance,
                        a.Cell(phri::IntentMethod::kIp, 0.3).position_variance));
}

TEST_CASE("intent evaluation: the endpoint error ellipse of errors drawn from a known Gaussian") {
  // Errors with covariance R diag(4, 1) mm² Rᵀ at 30°, mean (1, −2) mm: the 95 % semi-axes are
  // √(5.99 · 4) and √(5.99 · 1) mm.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N01(0, 1);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  std::vector<phri::IntentScore> trials(200000);
  for (auto& t : trials) {
    const double a = 2e-3 * N01(rng), b = 1e-3 * N01(rng);
    t.endpoint_error = Eigen::Vector2d(1e-3 + c * a - s * b, -2e-3 + s * a + c * b);
  }
  const phri::ErrorEllipse e = phri::EndpointErrorEllipse(trials);
  CHECK(e.mean.x() == Approx(1e-3).margin(2e-5));
  CHECK(e.mean.y() == Approx(-2e-3).margin(2e-5));
  CHECK(e.major == Approx(std::sqrt(5.991464547107979) * 2e-3).epsilon(0.01));
  CHECK(e.minor == Approx(std::sqrt(5.991464547107979) * 1e-3).epsilon(0.01));
  CHECK(e.angle == Approx(M_PI / 6).margin(0.01));
}

TEST_CASE("intent evaluation: pHRIP-q tracks the paths with the Sawyer and is scored through its forward kinematics") {
  const phri::RobotModel robot = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  Eigen::VectorXd home(7);
  home << 0, -0.9, 0, 1.8, 0, 0.6, 0;
  phri::HandlePhysics ph;
  std::mt19937_64 rng(2);
  double worst = 0;
  for (const phri::IntentTask task : {phri::IntentTask::kTwoTargets, phri::IntentTask::kObstacle})
    for (const phri::IntentTrial& t : phri::GenerateIntentTrials(task, 0, 2, ph, rng)) {
      const Eigen::MatrixXd q = phri::RobotJointPath(robot, home, t.truth);
      worst = test::Worst(worst, (phri::RobotEndpointPath(robot, home, q) - t.truth).cwiseAbs().maxCoeff());
    }
  CHECK(worst < 1e-6);  // the robot's endpoint follows every path within a micrometre
  phri::IntentEvaluationOptions o;
  o.train_per_label = 12;
  o.test_per_label = 3;
  o.observed_fractions = {0.3};
  o.force_variances = {0.3};
  o.position_variances = {1e-6};
  o.robot = &robot;
  o.robot_home = home;
  const phri::IntentEvaluation e = phri::EvaluateIntent(phri::IntentTask::kTwoTargets, o);
  double q = 0, prior = 0;
  for (const auto& t : e.Cell(phri::IntentMethod::kPhripJointForce, 0.3).trials) q += t.rmse;
  for (const auto& t : e.Cell(phri::IntentMethod::kPriorMean, 0.3).trials) prior += t.rmse;
  CHECK(e.Cell(phri::IntentMethod::kPhripJointForce, 0.3).trials.size() == 6);
  CHECK(q < prior);
}
