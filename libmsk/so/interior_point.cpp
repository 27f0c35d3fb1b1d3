#include "msk/so/interior_point.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <mutex>

namespace msk {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt treats bounds beyond ±1e19 as absent.
constexpr double kInfinite = 1e19;

class ActivationProblem : public Ipopt::TNLP {
 public:
  const Eigen::MatrixXd* A = nullptr;
  const Eigen::VectorXd* b = nullptr;
  const Eigen::VectorXd* lower = nullptr;
  const Eigen::VectorXd* upper = nullptr;
  double p = 2;
  Eigen::VectorXd start, solution;
  Ipopt::SolverReturn status = Ipopt::UNASSIGNED;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = static_cast<Index>(A->cols());
    m = static_cast<Index>(A->rows());
    nnz_jac = n * m;  // dense A
    nnz_h = n;        // diagonal Hessian
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = std::max((*lower)[i], -kInfinite);
      xu[i] = std::min((*upper)[i], kInfinite);
    }
    for (Index j = 0; j < m; ++j) gl[j] = gu[j] = (*b)[j];
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = start[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0;
    for (Index i = 0; i < n; ++i) f += std::pow(std::fabs(x[i]), p);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = p * std::pow(std::fabs(x[i]), p - 1) * (x[i] < 0 ? -1.0 : 1.0);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd>(g, m).noalias() = *A * xv;
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    Index k = 0;
    for (Index j = 0; j < m; ++j)
      for (Index i = 0; i < n; ++i, ++k) {
        if (values) values[k] = (*A)(j, i);
        else {
          rows[k] = j;
          cols[k] = i;
        }
      }
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number sigma, Index, const Number*, bool, Index, Index* rows, Index* cols, Number* values) override {
    for (Index i = 0; i < n; ++i) {
      if (values) {
        // p(p−1)|x|^{p−2}; for p < 2 bounded away from the singularity at 0.
        const double ax = p < 2 ? std::max(std::fabs(x[i]), 1e-8) : std::fabs(x[i]);
        values[i] = sigma * p * (p - 1) * (p == 2 ? 1.0 : std::pow(ax, p - 2));
      } else {
        rows[i] = cols[i] = i;
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn s, Index n, const Number* x, const Number*, const Number*, Index, const Number*, const Number*,
                         Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status = s;
    solution = Eigen::Map<const Eigen::VectorXd>(x, n);
  }
};

}  // namespace

struct InteriorPointSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<ActivationProblem> problem;
  double configured_exponent = -1;
};

InteriorPointSolver::InteriorPointSolver(InteriorPointOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  o.SetNumericValue("tol", options.tolerance);
  o.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  // Debian 12 ships Ipopt 3.11, whose time guard is max_cpu_time (max_wall_time came in 3.14); a
  // single-threaded solve uses as much CPU as wall-clock time.
  o.SetNumericValue("max_cpu_time", options.max_seconds);
  o.SetStringValue("jac_c_constant", "yes");
  o.SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
  o.SetStringValue("mu_strategy", "adaptive");
  // A warm start sits close to the solution: begin with a small barrier and little push away
  // from the bounds.
  o.SetNumericValue("mu_init", 1e-3);
  o.SetNumericValue("bound_push", 1e-6);
  o.SetNumericValue("bound_frac", 1e-6);
  if (impl_->app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
  impl_->problem = new ActivationProblem();
}

InteriorPointSolver::~InteriorPointSolver() = default;

InteriorPointReport InteriorPointSolver::Solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                                               const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper,
                                               double exponent, Eigen::VectorXd& x) {
  const Eigen::MatrixXd Ad = A;
  const Eigen::VectorXd bd = b, ld = lower, ud = upper;
  ActivationProblem& P = *impl_->problem;
  P.A = &Ad;
  P.b = &bd;
  P.lower = &ld;
  P.upper = &ud;
  P.p = exponent;
  if (x.size() != A.cols()) x = Eigen::VectorXd::Zero(A.cols());
  P.start = x.cwiseMax(ld).cwiseMin(ud);
  if (impl_->configured_exponent != exponent) {
    impl_->app->Options()->SetStringValue("hessian_constant", exponent == 2 ? "yes" : "no");
    impl_->configured_exponent = exponent;
  }
  // Debian 12's Ipopt 3.11 solves its linear systems with MUMPS, which is not thread-safe, and
  // (unlike Ipopt 3.14) does not keep two solves from calling it at once: SO workspaces on
  // several threads take turns here. Only frames the dense path cannot settle come this way.
  static std::mutex mumps;
  const std::lock_guard<std::mutex> one_at_a_time(mumps);
  const Ipopt::ApplicationReturnStatus s = impl_->app->OptimizeTNLP(impl_->problem);
  InteriorPointReport rep;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  rep.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  if (P.solution.size() == A.cols()) x = P.solution;
  // Polish: an interior point stops with the equalities met to about its tolerance; one
  // least-norm correction over the variables off their bounds removes the rest,
  // x += A_Fᵀ (A_F A_Fᵀ)⁻¹ (b − A x), without moving the bounded ones.
  if (Ad.rows() > 0) {
    Eigen::MatrixXd AF = Ad;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (x[i] <= ld[i] + 1e-9 || x[i] >= ud[i] - 1e-9) AF.col(i).setZero();
    const Eigen::MatrixXd H = AF * AF.transpose();
    const Eigen::LDLT<Eigen::MatrixXd> f(H);
    if (f.info() == Eigen::Success && f.rcond() > 1e-12) {
      const Eigen::VectorXd dx = AF.transpose() * f.solve(bd - Ad * x);
      const Eigen::VectorXd y = x + dx;
      if (y.allFinite() && (y.array() >= ld.array() - 1e-12).all() && (y.array() <= ud.array() + 1e-12).all()) x = y;
    }
  }
  rep.residual = Ad.rows() > 0 ? (Ad * x - bd).cwiseAbs().maxCoeff() : 0.0;
  rep.converged = s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
  if (!rep.converged) {
    switch (s) {
      case Ipopt::Infeasible_Problem_Detected: rep.message = "infeasible: the muscles cannot produce these torques within their bounds"; break;
      case Ipopt::Maximum_Iterations_Exceeded: rep.message = "iteration limit reached"; break;
      case Ipopt::Restoration_Failed: rep.message = "restoration failed (likely infeasible)"; break;
      default: rep.message = "Ipopt status " + std::to_string(static_cast<int>(s));
    }
  }
  return rep;
}

}  // namespace msk
