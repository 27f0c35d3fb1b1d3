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
/// iteration stops without convergence.
///
/// Then SolveBoundedLeastViolation gives the compromise
///   min ½‖x‖² + ‖A x − b‖² / (2ε)  subject to  l ≤ x ≤ u,
/// the bounded activations nearest to meeting the torques in the least-squares sense (ε small:
/// the norm only breaks ties), whose dual D(λ) − ε‖λ‖²/2 is strongly concave and bounded, so the
/// same iteration converges; and its residual r proves the problem infeasible when it is (Farkas:
/// no l ≤ x ≤ u meets |A x − b| ≤ tol row by row when bᵀd > Σ_i max(y_i l_i, y_i u_i) + tol‖d‖₁,
/// y = Aᵀd, for some d; d = r is one whenever the violation exceeds the tolerance). An unproven
/// failure is left to the general solver.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/QR>
#include <vector>

namespace msk {

struct LeastNormReport {
  bool converged = false;
  bool infeasible = false;  ///< proven (module comment): no x within the bounds meets A x = b within tol in every row
  int iterations = 0;
  double residual = 0;  ///< max |A x − b|
};

/// Per-thread scratch, sized on first use.
struct LeastNormWorkspace {
  Eigen::VectorXd g, r, d, lambda_trial, x_trial, lambda_relaxed;
  // SolveBoundedLeastViolation's stages: the last stage's multiplier, and a failed first attempt;
  // the ε its last compromise (lambda_relaxed) was for, if it converged.
  Eigen::VectorXd lambda_stage, lambda_first, x_first;
  double eps_relaxed = 0;
  Eigen::MatrixXd H;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  // SolveBoundedLeastViolation's proof: the free columns and a rank-revealing QR of them.
  std::vector<Eigen::Index> free_columns;
  Eigen::MatrixXd A_free;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
};

/// Solves the problem above. `lambda` (size m) is the starting multiplier (warm start) and
/// returns the final one; pass a zero-size vector to start from the unconstrained minimum-norm
/// solution's multiplier (A Aᵀ)⁻¹ b. `x` returns the solution. Converged when |A x − b| ≤ tol
/// in every row.
LeastNormReport SolveBoundedLeastNorm(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                                      const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper,
                                      Eigen::VectorXd& lambda, Eigen::VectorXd& x, LeastNormWorkspace& ws, double tol = 1e-9,
                                      int max_iterations = 100);

/// Whether d proves that no l ≤ x ≤ u has |A x − b| ≤ tol in every row (the Farkas test of the
/// module comment, with a round-off margin).
bool ProvesNoSolutionWithin(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                            const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper,
                            const Eigen::Ref<const Eigen::VectorXd>& d, double tol);

/// The least-squares compromise of the module comment, ε = `relative_eps`·‖A‖²/m (so that it
/// scales with the problem), from the unconstrained minimum-norm multiplier. `x` returns it; the
/// report's residual is its max |A x − b|, `converged` whether the iteration reached stationarity,
/// `infeasible` whether its residual proves that no x within the bounds meets |A x − b| ≤
/// certify_tol in every row. With `warm`, the compromise this workspace last computed is for a
/// neighbouring problem of the same rows (the last frame's): its multiplier is tried first.
LeastNormReport SolveBoundedLeastViolation(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                                           const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper,
                                           Eigen::VectorXd& x, LeastNormWorkspace& ws, double certify_tol, double relative_eps = 1e-10,
                                           int max_iterations = 100, bool warm = false);

}  // namespace msk
