#pragma once
/// @file
/// The dense fast path of static optimisation with exponent 2 (docs/requirements.md §6): the smallest
/// activations (in the sum of squares) that meet linear equalities inside their bounds,
///   min ½‖x‖²  subject to  A x = b,  l ≤ x ≤ u.
/// Strictly convex, so its dual is a smooth concave function of the multipliers λ alone,
///   D(λ) = bᵀλ + Σ_i min_{l_i ≤ x_i ≤ u_i} (½ x_i² − (Aᵀλ)_i x_i),  with  x(λ) = clamp(Aᵀλ, l, u),
/// and ∇D = b − A x(λ). It is maximised by a semismooth Newton iteration (the generalized
/// Hessian is −A_F A_Fᵀ over the free variables F) with a backtracking line search on D; the
/// primal solution is x(λ*). With m (the number of constraints) tiny and n a few dozen, one
/// iteration is an m x m Cholesky factorisation, so a frame costs microseconds where an
/// interior-point solver's setup costs milliseconds. Infeasible problems make D unbounded: the
/// iteration stops without convergence and the caller falls back to the general solver.

#include <Eigen/Core>
#include <Eigen/Cholesky>

namespace msk {

struct LeastNormReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0;  ///< max |A x − b|
};

/// Per-thread scratch, sized on first use.
struct LeastNormWorkspace {
  Eigen::VectorXd g, r, d, lambda_trial, x_trial;
  Eigen::MatrixXd H;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

/// Solves the problem above. `lambda` (size m) is the starting multiplier (warm start) and
/// returns the final one; pass a zero-size vector to start from the unconstrained minimum-norm
/// solution's multiplier (A Aᵀ)⁻¹ b. `x` returns the solution. Converged when |A x − b| ≤ tol
/// in every row.
LeastNormReport SolveBoundedLeastNorm(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                                      const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper,
                                      Eigen::VectorXd& lambda, Eigen::VectorXd& x, LeastNormWorkspace& ws, double tol = 1e-9,
                                      int max_iterations = 100);

}  // namespace msk
