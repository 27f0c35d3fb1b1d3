// The two static-optimisation solvers on problems with known answers: the dual Newton fast
// path against the closed form (no bound active) and against Ipopt (bounds active), and both
// on an infeasible problem.

#include <catch2/catch.hpp>
#include <random>

#include "msk/so/bounded_least_norm.hpp"
#include "msk/so/interior_point.hpp"

namespace {

struct Problem {
  Eigen::MatrixXd A;
  Eigen::VectorXd b, lo, hi;
};

// Muscle-like: m coordinates, n actuators, generalized force per activation of either sign up
// to `scale`, torques reachable by activations near `level`.
Problem Random(int m, int n, double level, unsigned seed, double scale = 50) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  Problem p;
  p.A.resize(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) p.A(i, j) = scale * U(rng);
  Eigen::VectorXd a(n);
  for (int j = 0; j < n; ++j) a[j] = level * (1 + 0.5 * U(rng));
  p.b = p.A * a;
  p.lo = Eigen::VectorXd::Zero(n);
  p.hi = Eigen::VectorXd::Ones(n);
  return p;
}

}  // namespace

TEST_CASE("so solvers: with no bound active the dense solver gives the closed form A^T (A A^T)^-1 b") {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Problem p = Random(7, 50, 0.3, seed);
    const Eigen::VectorXd closed = p.A.transpose() * (p.A * p.A.transpose()).ldlt().solve(p.b);
    p.lo.setConstant(-10);  // far away: no bound can be active
    p.hi.setConstant(10);
    Eigen::VectorXd lambda, x;
    msk::LeastNormWorkspace ws;
    const msk::LeastNormReport r = msk::SolveBoundedLeastNorm(p.A, p.b, p.lo, p.hi, lambda, x, ws);
    INFO("seed " << seed);
    REQUIRE(r.converged);
    CHECK(r.iterations <= 1);
    CHECK((x - closed).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("so solvers: with bounds active the dense solver and Ipopt find the same minimum") {
  msk::InteriorPointOptions o;
  o.tolerance = 1e-12;
  o.constraint_tolerance = 1e-10;
  msk::InteriorPointSolver ipopt(o);
  int active_seen = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    // Activations around 0.05 with many muscles pushing the "wrong" way: the optimum rests
    // many of them on the lower bound.
    Problem p = Random(7, 50, 0.05, 100 + seed);
    p.lo.setConstant(0.01);
    Eigen::VectorXd lambda, x;
    msk::LeastNormWorkspace ws;
    const msk::LeastNormReport r = msk::SolveBoundedLeastNorm(p.A, p.b, p.lo, p.hi, lambda, x, ws);
    Eigen::VectorXd y = Eigen::VectorXd::Constant(50, 0.1);
    const msk::InteriorPointReport s = ipopt.Solve(p.A, p.b, p.lo, p.hi, 2.0, y);
    INFO("seed " << seed << ": dense " << r.iterations << " iterations, ipopt " << s.iterations << ", residual " << s.residual);
    REQUIRE(r.converged);
    REQUIRE(s.converged);
    CHECK(r.residual < 1e-9);
    CHECK(s.residual < 1e-8);
    CHECK((x - y).cwiseAbs().maxCoeff() < 1e-6);
    CHECK(x.minCoeff() >= 0.01);
    CHECK(x.maxCoeff() <= 1.0);
    for (int j = 0; j < 50; ++j) active_seen += x[j] <= 0.01 + 1e-12;
    // Warm start from the solution converges at once.
    const msk::LeastNormReport again = msk::SolveBoundedLeastNorm(p.A, p.b, p.lo, p.hi, lambda, x, ws);
    CHECK(again.iterations == 0);
  }
  CHECK(active_seen > 100);  // the problems did exercise the bounds
}

TEST_CASE("so solvers: exponent 3 by Ipopt meets the constraints and beats the exponent-2 solution on its own cost") {
  msk::InteriorPointSolver ipopt;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Problem p = Random(5, 30, 0.2, 300 + seed);
    Eigen::VectorXd x2, lambda;
    msk::LeastNormWorkspace ws;
    REQUIRE(msk::SolveBoundedLeastNorm(p.A, p.b, p.lo, p.hi, lambda, x2, ws).converged);
    Eigen::VectorXd x3 = x2;
    const msk::InteriorPointReport r = ipopt.Solve(p.A, p.b, p.lo, p.hi, 3.0, x3);
    REQUIRE(r.converged);
    CHECK(r.residual < 1e-8);
    CHECK(x3.array().pow(3).sum() <= x2.array().pow(3).sum() + 1e-12);
    CHECK(x3.array().pow(2).sum() >= x2.array().pow(2).sum() - 1e-12);  // and loses on the other's
  }
}

TEST_CASE("so solvers: torques beyond the actuators' reach are reported as not solved by both") {
  Problem p = Random(7, 50, 0.3, 7);
  p.b *= 40;  // needs activations far above 1
  Eigen::VectorXd lambda, x;
  msk::LeastNormWorkspace ws;
  const msk::LeastNormReport r = msk::SolveBoundedLeastNorm(p.A, p.b, p.lo, p.hi, lambda, x, ws);
  CHECK_FALSE(r.converged);
  CHECK(r.residual > 1.0);
  msk::InteriorPointSolver ipopt;
  Eigen::VectorXd y;
  const msk::InteriorPointReport s = ipopt.Solve(p.A, p.b, p.lo, p.hi, 2.0, y);
  CHECK_FALSE(s.converged);
  CHECK_FALSE(s.message.empty());
}
