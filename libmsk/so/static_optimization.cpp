#include "msk/so/static_optimization.hpp"

#include <cmath>
#include <stdexcept>

#include "msk/model/coupler_jacobian.hpp"
#include "msk/path/opensim_moment_arm.hpp"

namespace msk {

StaticOptimizer::StaticOptimizer(const Model& model, StaticOptimizationOptions options)
    : model_(model),
      options_(std::move(options)),
      independent_(model.IndependentCoordinates()),
      actuator_ws_(model, independent_),
      paths_ws_(model, ForcePathConvention(model.path_convention)),
      lengths_ws_(model) {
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
  const Eigen::Index ni = static_cast<Eigen::Index>(independent_.size());
  J_.resize(model.num_coordinates(), ni);
  R_.resize(nm, ni);
  L_.resize(nm);
  speed_.resize(nm);
  G_.resize(ni, nm + nx + nr);
  g0_.resize(ni);
  tau_.resize(ni);
  actuator_column_.resize(ni);
  active_.resize(nm + nx + nr);
  passive_.resize(nm + nx + nr);
  u_ind_.resize(ni);
  rows_.reserve(static_cast<size_t>(ni));
  cols_.reserve(static_cast<size_t>(nm + nx + nr));
  last_rows_.reserve(static_cast<size_t>(ni));
  last_ = Eigen::VectorXd::Zero(nm + nx + nr);
}

StaticOptimizer::~StaticOptimizer() = default;

void StaticOptimizer::Solve(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
                            const Eigen::Ref<const Eigen::VectorXd>& tau_id, const Eigen::VectorXd& fixed, SoFrameResult& out) {
  const int nm = num_muscles(), na = num_actuators(), nx = static_cast<int>(actuators_.size()), nr = na - nm - nx;
  const Eigen::Index ni = static_cast<Eigen::Index>(independent_.size());
  const bool opensim = options_.objective == SoObjective::kOpenSim;
  const bool flv = options_.force_model == SoForceModel::kForceLengthVelocity;
  if (opensim && options_.opensim_moment_arms) {
    // OpenSim applies path tension with its contact points held in their bodies, which is not
    // −dL/dq (path/opensim_moment_arm.hpp); its objective balances the torques the way it does,
    // with the fibre velocities its own lengthening speed gives.
    CalcPathLengths(model_, paths_, q, lengths_ws_, L_);
    CalcOpenSimAppliedMomentArms(model_, paths_, q, independent_, lengths_ws_, R_, 1e-6, &speed_arms_);
    for (Eigen::Index j = 0; j < ni; ++j) u_ind_[j] = u[independent_[static_cast<size_t>(j)]];
    speed_.noalias() = -speed_arms_ * u_ind_;
  } else {
    CalcLengthsAndMomentArms(model_, paths_, q, independent_, paths_ws_, L_, R_);
    if (lengths_ws_.convention != paths_ws_.convention) CalcPathLengths(model_, paths_, q, lengths_ws_, L_);
    for (Eigen::Index j = 0; j < ni; ++j) u_ind_[j] = u[independent_[static_cast<size_t>(j)]];
    speed_.noalias() = -R_ * u_ind_;  // MTU lengthening speeds, dL/dt = −Σ_j r_j u_j
  }
  for (int i = 0; i < nm; ++i) {
    const double v = speed_[i];
    const MuscleForceLaw& law = laws_[static_cast<size_t>(i)];
    // OpenSim's optimal force is the rigid-tendon one; the torque objective keeps the tendon's
    // compliance for the passive force it adds (force_law.hpp).
    const MuscleForceCoefficients c = !flv ? law.Ideal() : opensim ? law.OpenSimOptimalForce(L_[i], v) : law.ForceLengthVelocityElastic(L_[i], v);
    active_[i] = c.active;
    passive_[i] = opensim ? 0.0 : c.passive;  // OpenSim overrides the muscle force with a·F_opt
  }
  G_.setZero();
  g0_.setZero();
  for (int i = 0; i < nm; ++i) {
    G_.col(i) = R_.row(i).transpose() * active_[i];
    g0_ += R_.row(i).transpose() * passive_[i];
  }
  if (nx > 0) UpdateActuatorKinematics(model_, q, actuator_ws_);
  for (int k = 0; k < nx; ++k) {
    const Actuator& a = model_.actuators[static_cast<size_t>(actuators_[static_cast<size_t>(k)])];
    CalcActuatorGeneralizedForce(a, actuator_ws_, actuator_column_);
    G_.col(nm + k) = actuator_column_ * a.optimal_force;
    active_[nm + k] = a.optimal_force;
    passive_[nm + k] = 0;
  }
  for (int r = 0; r < nr; ++r) {
    const ReserveActuator& a = options_.reserves[static_cast<size_t>(r)];
    for (Eigen::Index j = 0; j < ni; ++j)
      if (independent_[static_cast<size_t>(j)] == a.coordinate) G_(j, nm + nx + r) = a.optimal_force;
    active_[nm + nx + r] = a.optimal_force;
    passive_[nm + nx + r] = 0;
  }
  CalcCouplerJacobian(model_, q, independent_, J_);
  tau_.noalias() = J_.transpose() * tau_id;

  // Rows to match, free columns, and the right-hand side without passive and fixed forces.
  std::vector<int>& rows = rows_;
  std::vector<int>& cols = cols_;
  rows.clear();
  cols.clear();
  for (Eigen::Index j = 0; j < ni; ++j)
    if (opensim || std::fabs(tau_[j]) >= options_.skip_below) rows.push_back(static_cast<int>(j));
  const bool any_fixed = fixed.size() == na;
  for (int i = 0; i < na; ++i)
    if (!any_fixed || std::isnan(fixed[i])) cols.push_back(i);
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size()), n = static_cast<Eigen::Index>(cols.size());
  Eigen::MatrixXd& A = A_;
  Eigen::VectorXd &b = b_, &lo = lo_, &hi = hi_, &x = x_, &a_all = a_all_;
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
  const Eigen::VectorXd& rhs = rhs_;
  rhs_.noalias() = tau_ - g0_ - G_ * a_all;  // a_all holds only the fixed activations here
  for (Eigen::Index r = 0; r < m; ++r) {
    b[r] = rhs[rows[static_cast<size_t>(r)]];
    for (Eigen::Index k = 0; k < n; ++k) A(r, k) = G_(rows[static_cast<size_t>(r)], cols[static_cast<size_t>(k)]);
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    lo[k] = lower_[cols[static_cast<size_t>(k)]];
    hi[k] = upper_[cols[static_cast<size_t>(k)]];
    x[k] = last_[cols[static_cast<size_t>(k)]];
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
  const double accepted_residual = std::max(options_.constraint_tolerance, 10 * options_.ipopt.constraint_tolerance);
  if (n == 0) {  // every actuator held: nothing to optimise, only to check
    out.solver = "none";
    solved = m == 0 || b.cwiseAbs().maxCoeff() <= options_.constraint_tolerance;
    if (!solved) out.message = "every actuator is held and the held forces do not balance the torques";
  } else if (options_.exponent == 2 && options_.dense_fast_path) {
    if (rows != last_rows_) lambda_.resize(0);  // a different system: start from its min-norm multiplier
    const LeastNormReport rep = SolveBoundedLeastNorm(A, b, lo, hi, lambda_, x, dense_ws_, options_.constraint_tolerance);
    out.iterations = rep.iterations;
    out.solver = "dense";
    solved = rep.converged;
    if (!solved) {
      lambda_.resize(0);
      // When no activations within their bounds meet the torques to the residual a general
      // solver's answer would have to meet (proven), Ipopt is not asked: the frame is reported
      // failed, with the bounded activations nearest to meeting them in the least-squares sense.
      const LeastNormReport fit = SolveBoundedLeastViolation(A, b, lo, hi, fit_, dense_ws_, accepted_residual);
      if (fit.infeasible) {
        proven_infeasible = true;
        x = fit_;
        out.iterations += fit.iterations;
        out.message = "infeasible: no activations within their bounds meet the torques (least-squares compromise, residual " +
                      std::to_string(fit.residual) + ")";
      }
    }
  }
  if (!solved && n > 0 && !proven_infeasible) {
    if (!ipopt_) ipopt_ = std::make_unique<InteriorPointSolver>(options_.ipopt);
    for (Eigen::Index k = 0; k < n; ++k) x[k] = last_[cols[static_cast<size_t>(k)]];
    const InteriorPointReport rep = ipopt_->Solve(A, b, lo, hi, options_.exponent, x);
    out.iterations = rep.iterations;
    out.solver = "ipopt";
    solved = rep.converged && rep.residual <= accepted_residual;
    out.message = rep.message;
    if (rep.converged && !solved) out.message = "constraint residual " + std::to_string(rep.residual) + " above tolerance";
  }
  last_rows_ = rows;
  for (Eigen::Index k = 0; k < n; ++k) a_all[cols[static_cast<size_t>(k)]] = x[k];
  out.converged = solved;
  out.constrained = static_cast<int>(m);
  out.activation = a_all;
  out.force = a_all.cwiseProduct(active_) + passive_;
  Ga_.noalias() = G_ * a_all;
  err_ = Ga_ + g0_ - tau_;
  for (int r : rows) out.residual = std::max(out.residual, std::fabs(err_[r]));
  for (int r = nm; r < na; ++r) out.reserve_torque = std::max(out.reserve_torque, std::fabs(out.force[r]));
  if (solved) last_ = a_all;
}

}  // namespace msk
