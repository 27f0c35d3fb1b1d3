// The two static-optimisation solvers on problems with known answers: the dual Newton fast
// path against the closed form (no bound active) and against Ipopt (bounds active), and both
// on an infeasible problem.

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {

// The first-order conditions of min ½‖A x − b‖² over the box, r = b − A x, y = Aᵀr: yᵢ = 0
// where l < xᵢ < u, yᵢ ≥ 0 at u, yᵢ ≤ 0 at l. Returns the largest violation, relative to ‖A‖‖r‖.
double LeastSquaresKktError(const Problem& p, const Eigen::VectorXd& x) {
  const Eigen::VectorXd r = p.b - p.A * x, y = p.A.transpose() * r;
  const double unit = p.A.norm() * r.norm();
  double worst = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const bool at_lower = x[i] <= p.lo[i], at_upper = x[i] >= p.hi[i];
    const double e = at_lower ? std::max(0.0, y[i]) : at_upper ? std::max(0.0, -y[i]) : std::abs(y[i]);
    worst = std::max(worst, e / unit);
  }
  return worst;
}

}  // namespace

TEST_CASE("so solvers: an infeasible problem is proven so, and its compromise is the bounded least-squares optimum") {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    Problem p = Random(7, 50, 0.3, 40 + seed);
    p.b *= 10.0 + seed;  // activations of 1.5 and more needed: beyond the bounds
    msk::LeastNormWorkspace ws;
    Eigen::VectorXd lambda, x;
    REQUIRE_FALSE(msk::SolveBoundedLeastNorm(p.A, p.b, p.lo, p.hi, lambda, x, ws).converged);
    const msk::LeastNormReport fit = msk::SolveBoundedLeastViolation(p.A, p.b, p.lo, p.hi, x, ws, 1e-8);
    INFO("seed " << seed << ": " << fit.iterations << " iterations, residual " << fit.residual);
    CHECK(fit.infeasible);
    CHECK(fit.residual > 1.0);
    CHECK(x.minCoeff() >= 0.0);
    CHECK(x.maxCoeff() <= 1.0);
    CHECK(LeastSquaresKktError(p, x) < 1e-6);  // measured up to 1.4e-8
    CHECK(LeastSquaresKktError(p, Eigen::VectorXd::Constant(50, 0.5)) > 1e-3);  // and the measure does tell: mid-range scores far worse
  }
}

TEST_CASE("so solvers: a feasible problem is never proven infeasible, and its compromise meets the torques") {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Problem p = Random(7, 50, 0.2, 60 + seed);
    msk::LeastNormWorkspace ws;
    Eigen::VectorXd x;
    const msk::LeastNormReport fit = msk::SolveBoundedLeastViolation(p.A, p.b, p.lo, p.hi, x, ws, 1e-8);
    INFO("seed " << seed << ": residual " << fit.residual);
    CHECK_FALSE(fit.infeasible);
    CHECK(fit.residual < 1e-6);
  }
}

TEST_CASE("so solvers: unbounded reserve columns take the rows they span out of the proof, not the others") {
  // Two rows carried by unbounded reserves: whatever those rows ask is met, so only the muscles'
  // rows can make the problem infeasible — and asked far beyond reach there, they do.
  Problem p = Random(6, 30, 0.2, 77);
  const Eigen::Index n = p.A.cols();
  p.A.conservativeResize(Eigen::NoChange, n + 2);
  p.A.col(n).setZero();
  p.A.col(n + 1).setZero();
  p.A(0, n) = 100;
  p.A(1, n + 1) = 100;
  p.lo.conservativeResize(n + 2);
  p.hi.conservativeResize(n + 2);
  p.lo.tail(2).setConstant(-std::numeric_limits<double>::infinity());
  p.hi.tail(2).setConstant(std::numeric_limits<double>::infinity());
  msk::LeastNormWorkspace ws;
  Eigen::VectorXd x;
  Problem reach = p;
  reach.b.head(2) *= 1e4;  // only the reserves' rows beyond the muscles: feasible with them
  msk::LeastNormReport fit = msk::SolveBoundedLeastViolation(reach.A, reach.b, reach.lo, reach.hi, x, ws, 1e-8);
  CHECK_FALSE(fit.infeasible);
  CHECK(fit.residual < 1e-8 * reach.b.cwiseAbs().maxCoeff());  // ε's trade against reserves of 1e3
  Problem beyond = p;
  beyond.b.tail(4) *= 40;  // the muscles' own rows beyond them
  fit = msk::SolveBoundedLeastViolation(beyond.A, beyond.b, beyond.lo, beyond.hi, x, ws, 1e-8);
  CHECK(fit.infeasible);
  CHECK(fit.residual > 1.0);
}

namespace {

// A MoBL-ARMS-like frame: 13 rows, 42 muscles of either sign reaching 30 % of the rows each, six
// unbounded reserves of 100 carrying the first six rows, and the others' torques up to 2.5 times
// what activations near 0.5 produce (feasible or not, by seed).
Problem WithReserves(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  const int m = 13, nm = 42, nr = 6, n = nm + nr;
  Problem p;
  p.A.setZero(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < nm; ++j) p.A(i, j) = U(rng) > 0.3 ? 0.0 : 50 * U(rng);
  for (int r = 0; r < nr; ++r) p.A(r, nm + r) = 100;
  Eigen::VectorXd a(nm);
  for (int j = 0; j < nm; ++j) a[j] = 0.5 * (1 + U(rng));
  p.b = p.A.leftCols(nm) * a * (1.0 + 0.3 * std::abs(U(rng)));
  for (int r = 0; r < nr; ++r) p.b[r] = 100 * U(rng);
  p.b.tail(m - nr) *= 1.5 + U(rng);
  p.lo = Eigen::VectorXd::Zero(n);
  p.hi = Eigen::VectorXd::Ones(n);
  p.lo.tail(nr).setConstant(-std::numeric_limits<double>::infinity());
  p.hi.tail(nr).setConstant(std::numeric_limits<double>::infinity());
  return p;
}

}  // namespace

TEST_CASE("so solvers: with unbounded reserves the compromise is still proven or met when the residual moves between stages") {
  // The continuation's scaled start λ·ε_last/ε assumes the residual stays; on these problems it
  // often moves, and from the scaled start alone the ascent ran away on 44 of these 400 seeds
  // (residuals of 40 to 9e6, nothing proven; 56 of these assertions then fail). The bounded
  // least-squares compromise is either proven infeasible with first-order conditions met, or
  // nearly meets the torques (the nearly infeasible seeds leave ε‖λ‖ of up to 1e-5).
  int proven = 0, met = 0;
  double worst_kkt = 0, worst_met = 0;
  for (unsigned seed = 1; seed <= 400; ++seed) {
    const Problem p = WithReserves(seed);
    msk::LeastNormWorkspace ws;
    Eigen::VectorXd x;
    const msk::LeastNormReport fit = msk::SolveBoundedLeastViolation(p.A, p.b, p.lo, p.hi, x, ws, 1e-6);
    INFO("seed " << seed << ": " << fit.iterations << " iterations, residual " << fit.residual);
    if (fit.infeasible) {
      ++proven;
      const double kkt = LeastSquaresKktError(p, x);
      worst_kkt = std::max(worst_kkt, kkt);
      CHECK(kkt < 1e-6);
    } else {
      ++met;
      worst_met = std::max(worst_met, fit.residual);
      CHECK(fit.residual < 1e-4);
    }
  }
  INFO(proven << " proven infeasible, " << met << " met, worst first-order error " << worst_kkt << ", worst residual met " << worst_met);
  CHECK(proven > 50);  // the seeds do reach both cases
  CHECK(met > 50);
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
