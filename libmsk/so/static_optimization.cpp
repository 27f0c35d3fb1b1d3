#include "msk/so/static_optimization.hpp"

#include <cmath>
#include <stdexcept>

#include "msk/model/coupler_jacobian.hpp"
#include "msk/path/opensim_moment_arm.hpp"

namespace msk {
namespace {

// A multiplier for the rows `from` (ascending coordinate indices) carried to the rows `to`: kept
// on the rows both have, 0 on the new ones. Left as it is if it is not `from`'s.
void CarryMultiplier(const std::vector<int>& from, const std::vector<int>& to, Eigen::VectorXd& lambda, Eigen::VectorXd& carried) {
  if (lambda.size() != static_cast<Eigen::Index>(from.size())) return;
  carried.setZero(static_cast<Eigen::Index>(to.size()));
  size_t i = 0;
  for (size_t j = 0; j < to.size(); ++j) {
    while (i < from.size() && from[i] < to[j]) ++i;
    if (i < from.size() && from[i] == to[j]) carried[static_cast<Eigen::Index>(j)] = lambda[static_cast<Eigen::Index>(i)];
  }
  lambda.swap(carried);
}

}  // namespace

SoProblem::SoProblem(const Model& model, StaticOptimizationOptions options)
    : model_(&model), options_(std::move(options)), independent_(model.IndependentCoordinates()) {
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const Muscle& d = model.muscles[static_cast<size_t>(m)];
    if (!d.applies_force) continue;
    muscles_.push_back(m);
    names_.push_back(d.name);
    laws_.emplace_back(d);
    paths_.push_back(&d.path);
  }
  const int nm = num_muscles();
  for (int k = 0; k < static_cast<int>(model.actuators.size()); ++k) {
    const Actuator& a = model.actuators[static_cast<size_t>(k)];
    if (!a.applies_force) continue;
    if (a.type == ActuatorType::kPath)
      throw std::invalid_argument("PathActuator '" + a.name + "': path actuators are not part of static optimisation yet");
    if (!(a.optimal_force > 0)) throw std::invalid_argument(std::string(to_string(a.type)) + " '" + a.name + "': optimal_force must be positive");
    actuators_.push_back(k);
    names_.push_back(a.name);
  }
  const int nx = static_cast<int>(actuators_.size()), nr = static_cast<int>(options_.reserves.size());
  lower_.resize(nm + nx + nr);
  upper_.resize(nm + nx + nr);
  for (int k = 0; k < nx; ++k) {
    const Actuator& a = model.actuators[static_cast<size_t>(actuators_[static_cast<size_t>(k)])];
    lower_[nm + k] = a.min_control;
    upper_[nm + k] = a.max_control;
  }
  // OpenSim 4.6 bounds its muscles' activations below by 0.01 in static optimisation (its log
  // prints "Bounds for 'X': 0.01 to 1"); the thesis' formulation allows 0. A control range in
  // the model file wins in both.
  const double default_lower = options_.objective == SoObjective::kOpenSim ? 0.01 : 0.0;
  for (int i = 0; i < nm; ++i) {
    const Muscle& d = model.muscles[static_cast<size_t>(muscles_[static_cast<size_t>(i)])];
    lower_[i] = d.settings.get(MuscleProperty::kMinControl, default_lower);
    upper_[i] = d.settings.get(MuscleProperty::kMaxControl, 1.0);
  }
  for (int r = 0; r < nr; ++r) {
    const ReserveActuator& a = options_.reserves[static_cast<size_t>(r)];
    bool independent = false;
    for (int c : independent_) independent = independent || c == a.coordinate;
    if (!independent)
      throw std::invalid_argument("reserve actuator on '" +
                                  (a.coordinate >= 0 && a.coordinate < model.num_coordinates() ? model.coordinates[static_cast<size_t>(a.coordinate)].name
                                                                                                : std::to_string(a.coordinate)) +
                                  "': only independent (unlocked, not coupler-driven) coordinates can carry one");
    if (!(a.optimal_force > 0)) throw std::invalid_argument("reserve actuator optimal force must be positive");
    names_.push_back(model.coordinates[static_cast<size_t>(a.coordinate)].name + "_reserve");
    lower_[nm + nx + r] = a.lower;
    upper_[nm + nx + r] = a.upper;
  }
}

SoWorkspace::SoWorkspace(const SoProblem& problem)
    : problem(&problem),
      actuators(problem.model(), problem.coordinates()),
      paths(problem.model(), ForcePathConvention(problem.model().path_convention)),
      lengths(problem.model()) {
  const Eigen::Index ni = static_cast<Eigen::Index>(problem.coordinates().size());
  const int nm = problem.num_muscles(), na = problem.num_actuators();
  J.resize(problem.model().num_coordinates(), ni);
  R.resize(nm, ni);
  L.resize(nm);
  speed.resize(nm);
  G.resize(ni, na);
  g0.resize(ni);
  tau.resize(ni);
  actuator_column.resize(ni);
  active.resize(na);
  passive.resize(na);
  u_ind.resize(ni);
  rows.reserve(static_cast<size_t>(ni));
  cols.reserve(static_cast<size_t>(na));
  last_rows.reserve(static_cast<size_t>(ni));
  last = Eigen::VectorXd::Zero(na);
}

const Eigen::VectorXd& CalcReportedLengths(const SoProblem& problem, SoWorkspace& ws) {
  if (ws.lengths_pending) {
    // ws.paths.q: the last pose, its couplers applied (applying them again changes nothing).
    CalcPathLengths(problem.model(), problem.paths(), ws.paths.q, ws.lengths, ws.L);
    ws.lengths_pending = false;
  }
  return ws.L;
}

void SolveSo(const SoProblem& problem, SoWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
             const Eigen::Ref<const Eigen::VectorXd>& tau_id, const Eigen::VectorXd& fixed, SoFrameResult& out) {
  const Model& model = problem.model();
  const StaticOptimizationOptions& options = problem.options();
  const std::vector<int>& independent = problem.coordinates();
  const std::vector<int>& actuators = problem.model_actuators();
  const int nm = problem.num_muscles(), na = problem.num_actuators(), nx = static_cast<int>(actuators.size()), nr = na - nm - nx;
  if (ws.problem != &problem)
    throw std::invalid_argument("static optimisation: the workspace was made for another problem");
  const Eigen::Index ni = static_cast<Eigen::Index>(independent.size());
  const bool opensim = options.objective == SoObjective::kOpenSim;
  const bool flv = options.force_model == SoForceModel::kForceLengthVelocity;
  if (opensim && options.opensim_moment_arms) {
    // OpenSim applies path tension with its contact points held in their bodies, which is not
    // −dL/dq (path/opensim_moment_arm.hpp); its objective balances the torques the way it does,
    // with the fibre velocities its own lengthening speed gives.
    CalcPathLengths(model, problem.paths(), q, ws.lengths, ws.L);
    ws.lengths_pending = false;
    CalcOpenSimAppliedMomentArms(model, problem.paths(), q, independent, ws.lengths, ws.R, 1e-6, &ws.speed_arms);
    for (Eigen::Index j = 0; j < ni; ++j) ws.u_ind[j] = u[independent[static_cast<size_t>(j)]];
    ws.speed.noalias() = -ws.speed_arms * ws.u_ind;
  } else {
    CalcLengthsAndMomentArms(model, problem.paths(), q, independent, ws.paths, ws.L, ws.R);
    // The force law reads the reported lengths only with force–length–velocity; otherwise they
    // wait for CalcReportedLengths (a second evaluation of every path at the pose, 17 % of a
    // MoBL-ARMS frame).
    ws.lengths_pending = ws.lengths.convention != ws.paths.convention;
    if (flv) CalcReportedLengths(problem, ws);
    for (Eigen::Index j = 0; j < ni; ++j) ws.u_ind[j] = u[independent[static_cast<size_t>(j)]];
    ws.speed.noalias() = -ws.R * ws.u_ind;  // MTU lengthening speeds, dL/dt = −Σ_j r_j u_j
  }
  for (int i = 0; i < nm; ++i) {
    const double v = ws.speed[i];
    const MuscleForceLaw& law = problem.force_laws()[static_cast<size_t>(i)];
    // OpenSim's optimal force is the rigid-tendon one; the torque objective keeps the tendon's
    // compliance for the passive force it adds (force_law.hpp).
    const MuscleForceCoefficients c = !flv ? law.Ideal() : opensim ? law.OpenSimOptimalForce(ws.L[i], v) : law.ForceLengthVelocityElastic(ws.L[i], v);
    ws.active[i] = c.active;
    ws.passive[i] = opensim ? 0.0 : c.passive;  // OpenSim overrides the muscle force with a·F_opt
  }
  ws.G.setZero();
  ws.g0.setZero();
  for (int i = 0; i < nm; ++i) {
    ws.G.col(i) = ws.R.row(i).transpose() * ws.active[i];
    ws.g0 += ws.R.row(i).transpose() * ws.passive[i];
  }
  if (nx > 0) UpdateActuatorKinematics(model, q, ws.actuators);
  for (int k = 0; k < nx; ++k) {
    const Actuator& a = model.actuators[static_cast<size_t>(actuators[static_cast<size_t>(k)])];
    CalcActuatorGeneralizedForce(a, ws.actuators, ws.actuator_column);
    ws.G.col(nm + k) = ws.actuator_column * a.optimal_force;
    ws.active[nm + k] = a.optimal_force;
    ws.passive[nm + k] = 0;
  }
  for (int r = 0; r < nr; ++r) {
    const ReserveActuator& a = options.reserves[static_cast<size_t>(r)];
    for (Eigen::Index j = 0; j < ni; ++j)
      if (independent[static_cast<size_t>(j)] == a.coordinate) ws.G(j, nm + nx + r) = a.optimal_force;
    ws.active[nm + nx + r] = a.optimal_force;
    ws.passive[nm + nx + r] = 0;
  }
  CalcCouplerJacobian(model, q, independent, ws.J);
  ws.tau.noalias() = ws.J.transpose() * tau_id;

  // Rows to match, free columns, and the right-hand side without passive and fixed forces.
  std::vector<int>& rows = ws.rows;
  std::vector<int>& cols = ws.cols;
  rows.clear();
  cols.clear();
  for (Eigen::Index j = 0; j < ni; ++j)
    if (opensim || std::fabs(ws.tau[j]) >= options.skip_below) rows.push_back(static_cast<int>(j));
  const bool any_fixed = fixed.size() == na;
  for (int i = 0; i < na; ++i)
    if (!any_fixed || std::isnan(fixed[i])) cols.push_back(i);
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size()), n = static_cast<Eigen::Index>(cols.size());
  Eigen::MatrixXd& A = ws.A;
  Eigen::VectorXd &b = ws.b, &lo = ws.lo, &hi = ws.hi, &x = ws.x, &a_all = ws.a_all;
  A.resize(m, n);
  b.resize(m);
  lo.resize(n);
  hi.resize(n);
  x.resize(n);
  a_all.setZero(na);
  if (any_fixed)
    for (int i = 0; i < na; ++i)
      if (!std::isnan(fixed[i])) a_all[i] = fixed[i];
  // noalias: Eigen then computes "rhs = τ − g0; rhs −= G a" in place, as it did for the
  // constructed vector, where an aliasing assignment would go through a temporary.
  const Eigen::VectorXd& rhs = ws.rhs;
  ws.rhs.noalias() = ws.tau - ws.g0 - ws.G * a_all;  // a_all holds only the fixed activations here
  for (Eigen::Index r = 0; r < m; ++r) {
    b[r] = rhs[rows[static_cast<size_t>(r)]];
    for (Eigen::Index k = 0; k < n; ++k) A(r, k) = ws.G(rows[static_cast<size_t>(r)], cols[static_cast<size_t>(k)]);
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    lo[k] = problem.lower()[cols[static_cast<size_t>(k)]];
    hi[k] = problem.upper()[cols[static_cast<size_t>(k)]];
    x[k] = ws.last[cols[static_cast<size_t>(k)]];
  }

  // The result's vectors keep their storage from frame to frame.
  out.converged = false;
  out.iterations = 0;
  out.residual = 0;
  out.reserve_torque = 0;
  out.constrained = 0;
  out.solver = "";
  out.message.clear();
  bool solved = false, proven_infeasible = false;
  // The largest residual a general solver's answer is accepted with.
  const double accepted_residual = std::max(options.constraint_tolerance, 10 * options.ipopt.constraint_tolerance);
  if (n == 0) {  // every actuator held: nothing to optimise, only to check
    out.solver = "none";
    solved = m == 0 || b.cwiseAbs().maxCoeff() <= options.constraint_tolerance;
    if (!solved) out.message = "every actuator is held and the held forces do not balance the torques";
  } else if (options.exponent == 2 && options.dense_fast_path) {
    if (rows != ws.last_rows) ws.lambda.resize(0);  // a different system: start from its min-norm multiplier
    out.solver = "dense";
    // When no activations within their bounds meet the torques to the residual a general
    // solver's answer would have to meet (proven), Ipopt is not asked: the frame is reported
    // failed, with the bounded activations nearest to meeting them in the least-squares sense.
    // A frame after one proven infeasible (a held grip the arm cannot balance lasts for frames)
    // tries the proof first, from the last frame's compromise, sparing the ascent that fails on
    // it (about 100 Newton steps) and most of the continuation. Also where a row's torque crossed
    // skip_below since (8 of the 27 such frames of tests/msk/pipeline's grip run, which started
    // cold before): the compromise's multiplier is carried over on the rows both frames match.
    const bool proof_first = ws.last_infeasible;
    if (proof_first && rows != ws.last_rows) CarryMultiplier(ws.last_rows, rows, ws.dense.lambda_relaxed, ws.carried);
    auto prove = [&] {
      const LeastNormReport fit = SolveBoundedLeastViolation(A, b, lo, hi, ws.fit, ws.dense, accepted_residual, 1e-10, 100, proof_first);
      if (!fit.infeasible) return;
      proven_infeasible = true;
      x = ws.fit;
      out.iterations += fit.iterations;
      out.message =
          "infeasible: no activations within their bounds meet the torques (least-squares compromise, residual " + std::to_string(fit.residual) + ")";
    };
    if (proof_first) prove();
    if (!proven_infeasible) {
      const LeastNormReport rep = SolveBoundedLeastNorm(A, b, lo, hi, ws.lambda, x, ws.dense, options.constraint_tolerance);
      out.iterations = rep.iterations;
      solved = rep.converged;
      if (!solved) {
        ws.lambda.resize(0);
        if (!proof_first) prove();
      }
    }
  }
  if (!solved && n > 0 && !proven_infeasible) {
    if (!ws.ipopt) ws.ipopt = std::make_unique<InteriorPointSolver>(options.ipopt);
    for (Eigen::Index k = 0; k < n; ++k) x[k] = ws.last[cols[static_cast<size_t>(k)]];
    const InteriorPointReport rep = ws.ipopt->Solve(A, b, lo, hi, options.exponent, x);
    out.iterations = rep.iterations;
    out.solver = "ipopt";
    solved = rep.converged && rep.residual <= accepted_residual;
    out.message = rep.message;
    if (rep.converged && !solved) out.message = "constraint residual " + std::to_string(rep.residual) + " above tolerance";
  }
  ws.last_rows = rows;
  ws.last_infeasible = proven_infeasible;
  for (Eigen::Index k = 0; k < n; ++k) a_all[cols[static_cast<size_t>(k)]] = x[k];
  out.converged = solved;
  out.constrained = static_cast<int>(m);
  out.activation = a_all;
  out.force = a_all.cwiseProduct(ws.active) + ws.passive;
  ws.Ga.noalias() = ws.G * a_all;
  ws.err = ws.Ga + ws.g0 - ws.tau;
  for (int r : rows) out.residual = std::max(out.residual, std::fabs(ws.err[r]));
  for (int r = nm; r < na; ++r) out.reserve_torque = std::max(out.reserve_torque, std::fabs(out.force[r]));
  if (solved) ws.last = a_all;
}

}  // namespace msk
