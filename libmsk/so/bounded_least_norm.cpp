#include "msk/so/bounded_least_norm.hpp"

#include <algorithm>
#include <cmath>

namespace msk {
namespace {

// x(λ) = clamp(Aᵀλ, l, u) and the dual value D(λ) (module comment).
double Dual(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& l,
            const Eigen::Ref<const Eigen::VectorXd>& u, const Eigen::VectorXd& lambda, Eigen::VectorXd& g, Eigen::VectorXd& x) {
  g.noalias() = A.transpose() * lambda;
  double D = b.dot(lambda);
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    x[i] = std::clamp(g[i], l[i], u[i]);
    D += 0.5 * x[i] * x[i] - g[i] * x[i];
  }
  return D;
}

}  // namespace

LeastNormReport SolveBoundedLeastNorm(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                                      const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u,
                                      Eigen::VectorXd& lambda, Eigen::VectorXd& x, LeastNormWorkspace& ws, double tol, int max_iterations) {
  const Eigen::Index m = A.rows(), n = A.cols();
  LeastNormReport rep;
  x.resize(n);
  ws.g.resize(n);
  ws.x_trial.resize(n);
  ws.H.resize(m, m);
  if (lambda.size() != m) {
    ws.H.noalias() = A * A.transpose();
    ws.ldlt.compute(ws.H);
    lambda = ws.ldlt.solve(b);
    if (!lambda.allFinite()) lambda.setZero(m);
  }
  double D = Dual(A, b, l, u, lambda, ws.g, x);
  // Regularisation of the generalized Hessian when fewer free variables than constraints
  // remain: scaled to A so that it only matters where A_F A_Fᵀ is singular.
  const double mu = 1e-12 * std::max(1.0, A.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(m, 1)));
  for (rep.iterations = 0; rep.iterations <= max_iterations; ++rep.iterations) {
    ws.r = b;
    ws.r.noalias() -= A * x;  // ∇D
    rep.residual = ws.r.size() ? ws.r.cwiseAbs().maxCoeff() : 0.0;
    if (rep.residual <= tol) {
      rep.converged = true;
      return rep;
    }
    if (rep.iterations == max_iterations) break;
    ws.H.setZero();
    for (Eigen::Index i = 0; i < n; ++i)
      if (ws.g[i] > l[i] && ws.g[i] < u[i]) ws.H.selfadjointView<Eigen::Lower>().rankUpdate(A.col(i));
    ws.H.triangularView<Eigen::StrictlyUpper>() = ws.H.transpose();  // the lower triangle mirrored, in place
    ws.H.diagonal().array() += mu;
    ws.ldlt.compute(ws.H);
    ws.d = ws.ldlt.solve(ws.r);
    if (!ws.d.allFinite()) break;
    // Backtracking (Armijo) on the concave dual along the Newton direction.
    const double slope = ws.r.dot(ws.d);
    double t = 1.0, Dt = 0;
    bool accepted = false;
    for (int k = 0; k < 60; ++k, t *= 0.5) {
      ws.lambda_trial = lambda + t * ws.d;
      Dt = Dual(A, b, l, u, ws.lambda_trial, ws.g, ws.x_trial);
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
  Dual(A, b, l, u, lambda, ws.g, x);
  ws.r = b;
  ws.r.noalias() -= A * x;
  rep.residual = ws.r.size() ? ws.r.cwiseAbs().maxCoeff() : 0.0;
  if (rep.residual > tol && std::isfinite(rep.residual)) {
    // Stalled near the solution (the regularised Newton step creeps when H is ill-conditioned
    // across scales, e.g. 1 N residual actuators beside 3000 N muscles): one unregularised
    // Newton step on the free set, kept if it stays inside the bounds and meets the tolerance.
    ws.H.setZero();
    for (Eigen::Index i = 0; i < n; ++i)
      if (ws.g[i] > l[i] && ws.g[i] < u[i]) ws.H.selfadjointView<Eigen::Lower>().rankUpdate(A.col(i));
    ws.H.triangularView<Eigen::StrictlyUpper>() = ws.H.transpose();  // the lower triangle mirrored, in place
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

}  // namespace msk
