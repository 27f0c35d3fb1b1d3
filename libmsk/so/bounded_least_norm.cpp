#include "msk/so/bounded_least_norm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msk {
namespace {

// x(λ) = clamp(Aᵀλ, l, u) and the dual value D(λ) − ε‖λ‖²/2 (module comment; ε = 0 for the
// exact problem).
double Dual(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& l,
            const Eigen::Ref<const Eigen::VectorXd>& u, const Eigen::VectorXd& lambda, Eigen::VectorXd& g, Eigen::VectorXd& x, double eps = 0) {
  g.noalias() = A.transpose() * lambda;
  double D = b.dot(lambda);
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    x[i] = std::clamp(g[i], l[i], u[i]);
    D += 0.5 * x[i] * x[i] - g[i] * x[i];
  }
  if (eps > 0) D -= 0.5 * eps * lambda.squaredNorm();
  return D;
}

// The generalized Hessian's negative over the free variables, A_F A_Fᵀ + shift·I, into ws.H.
void FreeSetHessian(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u,
                    LeastNormWorkspace& ws, double shift) {
  ws.H.setZero();
  for (Eigen::Index i = 0; i < A.cols(); ++i)
    if (ws.g[i] > l[i] && ws.g[i] < u[i]) ws.H.selfadjointView<Eigen::Lower>().rankUpdate(A.col(i));
  ws.H.triangularView<Eigen::StrictlyUpper>() = ws.H.transpose();  // the lower triangle mirrored, in place
  if (shift != 0) ws.H.diagonal().array() += shift;
}

// The damped semismooth Newton ascent on D − ε‖λ‖²/2 from lambda (x = x(λ) on entry and
// return), until max|∇| ≤ tol, a step fails, or the dual runs away. ws.r holds the last
// gradient b − A x − ελ, ws.d the last step. Returns whether it converged.
bool Ascend(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& l,
            const Eigen::Ref<const Eigen::VectorXd>& u, double eps, double mu, Eigen::VectorXd& lambda, Eigen::VectorXd& x, LeastNormWorkspace& ws,
            double tol, int max_iterations, LeastNormReport& rep) {
  double D = Dual(A, b, l, u, lambda, ws.g, x, eps);
  double best = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (rep.iterations = 0; rep.iterations <= max_iterations; ++rep.iterations) {
    ws.r = b;
    ws.r.noalias() -= A * x;  // ∇D
    if (eps > 0) ws.r -= eps * lambda;
    rep.residual = ws.r.size() ? ws.r.cwiseAbs().maxCoeff() : 0.0;
    if (rep.residual <= tol) return true;
    // With ε > 0 (a bounded, strongly concave dual) a gradient within 1e4 of the tolerance that
    // sets no new low for 10 steps has met round-off: λ = r/ε grows to 1e7 and more as ε falls,
    // x = clamp(Aᵀλ) keeps only so many digits, and further steps wander at that level
    // (MoBL-ARMS frames far beyond its strength ran every stage to its limit there). Larger
    // gradients that stall are an ascent creeping from a wrong free set, which goes on.
    if (eps > 0 && rep.residual <= 1e4 * tol) {
      if (rep.residual < best) best = rep.residual, stalled = 0;
      else if (++stalled == 10) break;
    }
    if (rep.iterations == max_iterations) break;
    FreeSetHessian(A, l, u, ws, mu + eps);
    ws.ldlt.compute(ws.H);
    ws.d = ws.ldlt.solve(ws.r);
    if (!ws.d.allFinite()) break;
    // Backtracking (Armijo) on the concave dual along the Newton direction.
    const double slope = ws.r.dot(ws.d);
    double t = 1.0, Dt = 0;
    bool accepted = false;
    for (int k = 0; k < 60; ++k, t *= 0.5) {
      ws.lambda_trial = lambda + t * ws.d;
      Dt = Dual(A, b, l, u, ws.lambda_trial, ws.g, ws.x_trial, eps);
      if (Dt >= D + 1e-4 * t * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    lambda = ws.lambda_trial;
    x = ws.x_trial;
    D = Dt;
    if (!std::isfinite(D) || lambda.cwiseAbs().maxCoeff() > 1e12) break;  // unbounded dual: infeasible
  }
  return false;
}

// Sizes x and the scratch for A (m x n) and returns the problem's scale max(1, ‖A‖²/m), which
// the regularisations are relative to.
double Size(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::VectorXd& x, LeastNormWorkspace& ws) {
  const Eigen::Index m = A.rows(), n = A.cols();
  x.resize(n);
  ws.g.resize(n);
  ws.x_trial.resize(n);
  ws.H.resize(m, m);
  return std::max(1.0, A.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(m, 1)));
}

// The minimum-norm solution's multiplier (A Aᵀ)⁻¹ b, zero where that is not finite.
void MinimumNormMultiplier(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& lambda,
                           LeastNormWorkspace& ws) {
  ws.H.noalias() = A * A.transpose();
  ws.ldlt.compute(ws.H);
  lambda = ws.ldlt.solve(b);
  if (!lambda.allFinite()) lambda.setZero(A.rows());
}

}  // namespace

bool ProvesNoSolutionWithin(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                            const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& d, double tol) {
  if (d.size() != A.rows() || !d.allFinite() || d.cwiseAbs().maxCoeff() == 0) return false;
  // sup over the box of dᵀA x, plus the most a residual within tol can add: dᵀ(A x − b) ≥
  // bᵀd − that for every admissible x, so a positive gap leaves no x within tol.
  // A column that d is orthogonal to up to round-off adds nothing (its bounds may be infinite).
  double reach = tol * d.lpNorm<1>(), scale = std::abs(b.dot(d)) + reach;
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const double y = A.col(i).dot(d);
    if (std::abs(y) <= 1e-12 * A.col(i).norm() * d.norm()) continue;
    const double best = std::max(y * l[i], y * u[i]);
    reach += best;
    scale += std::abs(best);
  }
  return b.dot(d) - reach > 1e-10 * scale;
}

LeastNormReport SolveBoundedLeastNorm(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                                      const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u,
                                      Eigen::VectorXd& lambda, Eigen::VectorXd& x, LeastNormWorkspace& ws, double tol, int max_iterations) {
  const Eigen::Index m = A.rows();
  LeastNormReport rep;
  const double scale = Size(A, x, ws);
  if (lambda.size() != m) MinimumNormMultiplier(A, b, lambda, ws);
  // Regularisation of the generalized Hessian when fewer free variables than constraints
  // remain: scaled to A so that it only matters where A_F A_Fᵀ is singular.
  const double mu = 1e-12 * scale;
  if (Ascend(A, b, l, u, 0.0, mu, lambda, x, ws, tol, max_iterations, rep)) {
    rep.converged = true;
    return rep;
  }
  Dual(A, b, l, u, lambda, ws.g, x);
  ws.r = b;
  ws.r.noalias() -= A * x;
  rep.residual = ws.r.size() ? ws.r.cwiseAbs().maxCoeff() : 0.0;
  if (rep.residual > tol && std::isfinite(rep.residual)) {
    // Stalled near the solution (the regularised Newton step creeps when H is ill-conditioned
    // across scales, e.g. 1 N residual actuators beside 3000 N muscles): one unregularised
    // Newton step on the free set, kept if it stays inside the bounds and meets the tolerance.
    FreeSetHessian(A, l, u, ws, 0.0);
    ws.ldlt.compute(ws.H);
    if (ws.ldlt.info() == Eigen::Success && ws.ldlt.isPositive()) {
      ws.d = ws.ldlt.solve(ws.r);
      ws.lambda_trial = lambda + ws.d;
      Dual(A, b, l, u, ws.lambda_trial, ws.g, ws.x_trial);
      ws.r = b;
      ws.r.noalias() -= A * ws.x_trial;
      const double polished = ws.r.size() ? ws.r.cwiseAbs().maxCoeff() : 0.0;
      if (ws.d.allFinite() && polished < rep.residual) {
        lambda = ws.lambda_trial;
        x = ws.x_trial;
        rep.residual = polished;
      }
    }
  }
  rep.converged = rep.residual <= tol;
  return rep;
}

LeastNormReport SolveBoundedLeastViolation(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                                           const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::VectorXd& x,
                                           LeastNormWorkspace& ws, double certify_tol, double relative_eps, int max_iterations, bool warm) {
  const Eigen::Index m = A.rows(), n = A.cols();
  LeastNormReport rep;
  const double scale = Size(A, x, ws);
  const double eps_min = relative_eps * scale;
  Eigen::VectorXd& lambda = ws.lambda_relaxed;
  // Stationary when the dual gradient b − A x − ελ is round-off of b.
  const double stationary = 1e-10 * std::max(1.0, b.size() ? b.cwiseAbs().maxCoeff() : 0.0);
  int total = 0;
  // The last frame's compromise (λ = r/ε, rescaled to this ε) is near this one's: from it the
  // final stage alone converges in 5–13 steps, against 100–300 for the whole continuation (27 of
  // the 27 frames after a proven one in the grip run of tests/msk/pipeline; where one stalls at
  // round-off above its tolerance it falls back after 30).
  bool settled = false;
  if (warm && lambda.size() == m && ws.eps_relaxed > 0 && lambda.allFinite()) {
    lambda *= ws.eps_relaxed / eps_min;
    settled = Ascend(A, b, l, u, eps_min, 0.0, lambda, x, ws, stationary, std::min(max_iterations, 30), rep);
    total += rep.iterations;
    rep.converged = settled;
  }
  if (!settled) MinimumNormMultiplier(A, b, lambda, ws);
  // By continuation: a small ε leaves the dual nearly flat along the directions no free
  // activation spans, where the iteration creeps; from ε = 1e-2·‖A‖²/m down by 100 each time,
  // each stage from the last one's solution (λ = r/ε: scaled up with 1/ε), every stage takes a
  // few dozen steps at most.
  double eps = std::max(1e-2 * scale, eps_min), last = eps;
  for (; !settled;) {
    ws.lambda_stage = lambda;
    lambda *= last / eps;
    rep.converged = Ascend(A, b, l, u, eps, 0.0, lambda, x, ws, stationary, max_iterations, rep);
    if (!rep.converged && last != eps) {
      // λ·ε_last/ε is the stage's optimum r/ε only if the residual r stays; where it moves, the
      // scaled multiplier can also throw the rows the free activations meet far off, and the
      // ascent creeps in Armijo-shortened steps from a wrong free set (a grip frame on MoBL-ARMS:
      // residual 3 055 after 100 steps, against 0.40 from the last stage's own multiplier in 3).
      // The attempt from that multiplier is made too, and the one nearer stationarity kept.
      total += rep.iterations;
      ws.lambda_first = lambda;
      ws.x_first = x;
      const double first = rep.residual;
      lambda = ws.lambda_stage;
      rep.converged = Ascend(A, b, l, u, eps, 0.0, lambda, x, ws, stationary, max_iterations, rep);
      if (!rep.converged && !(rep.residual < first)) {
        lambda = ws.lambda_first;
        x = ws.x_first;
        rep.residual = first;
      }
    }
    total += rep.iterations;
    if (eps <= eps_min) break;
    last = eps;
    eps = std::max(1e-2 * eps, eps_min);
  }
  rep.iterations = total;
  ws.eps_relaxed = rep.converged ? eps_min : 0;  // a warm start's multiplier, if it is one
  ws.r = b;
  ws.r.noalias() -= A * x;
  rep.residual = ws.r.size() ? ws.r.cwiseAbs().maxCoeff() : 0.0;
  // At the least-squares optimum (ε → 0) d = r proves infeasibility with the gap ‖r‖²: every
  // activation is at the bound that maximises yᵢxᵢ, y = Aᵀr, or free with yᵢ = 0. At ε > 0 the
  // free ones have yᵢ = εxᵢ, which an unbounded reserve turns into an infinite sup; r is
  // therefore taken without its part in the span of the free columns (an O(ε) change).
  ws.free_columns.clear();
  for (Eigen::Index i = 0; i < n; ++i)
    if (x[i] > l[i] && x[i] < u[i]) ws.free_columns.push_back(i);
  ws.d = ws.r;
  if (!ws.free_columns.empty()) {
    ws.A_free.resize(m, static_cast<Eigen::Index>(ws.free_columns.size()));
    for (size_t k = 0; k < ws.free_columns.size(); ++k) ws.A_free.col(static_cast<Eigen::Index>(k)) = A.col(ws.free_columns[k]);
    ws.qr.compute(ws.A_free);
    const Eigen::Index rank = ws.qr.rank();
    if (rank >= m) return rep;  // the free activations span every row: nothing to prove
    const auto Q = ws.qr.householderQ();
    ws.lambda_trial = Q.transpose() * ws.d;  // d in the basis of the free columns' span, then the rest
    ws.lambda_trial.head(rank).setZero();
    ws.d = Q * ws.lambda_trial;
  }
  rep.infeasible = ProvesNoSolutionWithin(A, b, l, u, ws.d, certify_tol);
  return rep;
}

}  // namespace msk
