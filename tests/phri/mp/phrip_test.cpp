// pHRIP and IP on generated reaches with handle physics: the force is F = m a + b v + bias + noise
// of the intended motion, and two targets make the prior bimodal. Checks the machinery (θ layout,
// phase, conditioning, continuation), not the method comparison (that is an evaluation run).

#include "phri/mp/phrip.hpp"

#include <catch2/catch.hpp>
#include <random>

namespace {

struct Trial {
  phri::PhripDemonstration demo;
  Eigen::Vector2d goal;
};

// Minimum-jerk reach of N samples at 100 Hz from the origin to `goal`, and the handle force.
Trial Reach(const Eigen::Vector2d& goal, int N, std::mt19937& rng, double force_noise = 0.5) {
  std::normal_distribution<double> g(0, 1);
  Trial t;
  t.goal = goal;
  t.demo.positions.resize(N, 2);
  t.demo.forces.resize(N, 2);
  const double T = (N - 1) / 100.0, m = 3, b = 10;
  for (int k = 0; k < N; ++k) {
    const double s = k / static_cast<double>(N - 1);
    const double pos = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    const double vel = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T;
    const double acc = (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
    t.demo.positions.row(k) = (pos * goal).transpose();
    t.demo.forces.row(k) = (m * acc * goal + b * vel * goal).transpose() + Eigen::RowVector2d(0.3 + force_noise * g(rng), 0.3 + force_noise * g(rng));
  }
  return t;
}

}  // namespace

TEST_CASE("phrip: theta layout, prior from demonstrations, and force-only inference tells the two targets apart") {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 0.01);
  const Eigen::Vector2d A(0.25, 0.10), B(0.10, 0.25);
  std::vector<phri::PhripDemonstration> demos;
  for (int j = 0; j < 30; ++j) demos.push_back(Reach((j % 2 ? A : B) + Eigen::Vector2d(g(rng), g(rng)), 200, rng).demo);
  phri::PhripOptions o;
  o.dmp.num_basis = 20;
  o.force_samples = 100;
  const phri::Phrip model(demos, o);
  CHECK(model.prior().mean.size() == 2 * 100 + 2 * 20 + 2);
  const Eigen::VectorXd th = model.Parameters(demos[0]);
  CHECK(th.tail(2).isApprox(demos[0].positions.row(199).transpose()));
  // The prior goal sits between the targets; 30 % of a reach to A pulls it to A.
  const Eigen::Vector2d prior_goal = model.prior().mean.tail(2);
  const Trial test = Reach(A, 200, rng);
  const Eigen::MatrixXd reference = Reach(0.5 * (A + B), 200, rng).demo.positions;
  const int v = 60;
  const phri::PhripInference f = model.Infer(test.demo.positions.topRows(v), test.demo.forces.topRows(v), reference,
                                             phri::PhripObservation::kForceOnly, 1.0);
  const Eigen::Vector2d goal_f = f.theta.tail(2);
  INFO("prior goal " << prior_goal.transpose() << ", force-only goal " << goal_f.transpose() << ", phase " << f.phase);
  CHECK((goal_f - A).norm() < 0.5 * (prior_goal - A).norm());
  CHECK(f.phase == Approx(0.3).margin(0.08));
  REQUIRE(f.trajectory.rows() == 200);
  CHECK((f.trajectory.row(199).transpose() - A).norm() < 0.5 * (prior_goal - A).norm());
  // Trajectory-only (IP) and force + trajectory use the rollout map; both see the target too.
  for (auto what : {phri::PhripObservation::kTrajectoryOnly, phri::PhripObservation::kForceAndTrajectory}) {
    const phri::PhripInference r = model.Infer(test.demo.positions.topRows(v), test.demo.forces.topRows(v), reference, what, 1e-4);
    const Eigen::Vector2d goal = r.theta.tail(2);
    INFO("goal " << goal.transpose());
    CHECK((goal - A).norm() < 0.5 * (prior_goal - A).norm());
  }
}

TEST_CASE("phrip: the rollout map is exact — the DMP from rest is affine in (w, g, y0)") {
  std::mt19937 rng(9);
  std::vector<phri::PhripDemonstration> demos;
  for (int j = 0; j < 6; ++j) demos.push_back(Reach(Eigen::Vector2d(0.2 + 0.01 * j, 0.1), 150, rng).demo);
  phri::PhripOptions o;
  o.dmp.num_basis = 10;
  o.force_samples = 20;
  const phri::Phrip model(demos, o);
  // Observing the full, noise-free trajectory of a demonstration's own θ recovers its rollout.
  const Eigen::VectorXd th = model.Parameters(demos[2]);
  const Eigen::MatrixXd traj = model.Trajectory(th, Eigen::Vector2d(0, 0));
  const phri::PhripInference r = model.Infer(traj, Eigen::MatrixXd::Zero(traj.rows(), 2), traj, phri::PhripObservation::kTrajectoryOnly, 1e-10);
  const Eigen::MatrixXd back = model.Trajectory(r.theta, Eigen::Vector2d(0, 0));
  INFO("max trajectory difference " << (back - traj).cwiseAbs().maxCoeff());
  CHECK((back - traj).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("phrip: the low-rank (Woodbury) force conditioning equals the dense Cholesky one") {
  std::mt19937 rng(21);
  std::vector<phri::PhripDemonstration> demos;
  for (int j = 0; j < 12; ++j) demos.push_back(Reach(Eigen::Vector2d(0.2 + 0.01 * j, 0.1 - 0.005 * j), 150, rng).demo);
  phri::PhripOptions o;
  o.dmp.num_basis = 10;
  o.force_samples = 80;
  const phri::Phrip fast(demos, o);
  o.low_rank = false;
  const phri::Phrip dense(demos, o);
  const Trial t = Reach(Eigen::Vector2d(0.23, 0.09), 150, rng);
  const phri::PhripInference a = fast.Infer(t.demo.positions.topRows(50), t.demo.forces.topRows(50), demos[3].positions, phri::PhripObservation::kForceOnly, 0.5);
  const phri::PhripInference b = dense.Infer(t.demo.positions.topRows(50), t.demo.forces.topRows(50), demos[3].positions, phri::PhripObservation::kForceOnly, 0.5);
  INFO("max difference " << (a.theta - b.theta).cwiseAbs().maxCoeff());
  CHECK((a.theta - b.theta).cwiseAbs().maxCoeff() < 1e-9 * (1 + b.theta.cwiseAbs().maxCoeff()));
}
