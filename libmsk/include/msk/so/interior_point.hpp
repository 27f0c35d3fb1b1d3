#pragma once
/// @file
/// The general static-optimisation solver (docs/requirements.md §6): Ipopt (Wächter & Biegler 2006) on
///   min Σ_i |x_i|^p  subject to  A x = b,  l ≤ x ≤ u,
/// with the exact gradient p|x|^{p−1}sign(x), the exact (diagonal) Hessian p(p−1)|x|^{p−2} and the
/// constant constraint Jacobian A. One Ipopt application is created per solver and reused for
/// every frame (its option parsing and setup are most of a small solve's cost), and each solve
/// starts from the x it is given — the previous frame's solution.

#include <Eigen/Core>
#include <memory>
#include <string>

namespace msk {

struct InteriorPointOptions {
  double tolerance = 1e-10;             ///< Ipopt tol (scaled KKT error)
  double constraint_tolerance = 1e-9;   ///< Ipopt constr_viol_tol (units of b)
  int max_iterations = 200;
  double max_seconds = 10;  ///< wall-clock guard per frame (Ipopt max_cpu_time): a stalled frame is reported, not waited on
};

struct InteriorPointReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0;  ///< max |A x − b| at the returned x
  std::string message;  ///< Ipopt's status when not converged
};

class InteriorPointSolver {
 public:
  explicit InteriorPointSolver(InteriorPointOptions options = {});
  ~InteriorPointSolver();
  InteriorPointSolver(const InteriorPointSolver&) = delete;
  InteriorPointSolver& operator=(const InteriorPointSolver&) = delete;

  /// x: the starting point on entry (moved inside the bounds), the solution on return.
  InteriorPointReport Solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                            const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper, double exponent,
                            Eigen::VectorXd& x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace msk
