#include "msk/ik/marker_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace msk {

namespace {
// The coordinates IK moves: independent of the couplers and not locked by the options.
std::vector<int> FreeCoordinates(const Model& model, const IkOptions& options) {
  std::vector<int> free;
  for (int c : model.IndependentCoordinates())
    if (std::find(options.locked.begin(), options.locked.end(), c) == options.locked.end()) free.push_back(c);
  return free;
}
}  // namespace

MarkerIk::MarkerIk(const Model& model, std::vector<IkMarkerTask> markers, std::vector<IkCoordinateTask> coordinates, IkOptions options)
    : model_(model),
      markers_(std::move(markers)),
      coords_(std::move(coordinates)),
      options_(std::move(options)),
      free_(FreeCoordinates(model, options_)),
      ws_(model),
      jac_(model, free_),
      point_jacobian_(3, static_cast<Eigen::Index>(free_.size())),
      p_(3, model.markers.size()),
      ldlt_(static_cast<Eigen::Index>(free_.size())) {
  for (const auto& t : markers_)
    if (t.marker < 0 || t.marker >= static_cast<int>(model.markers.size())) throw std::invalid_argument("IK: marker task index out of range");
  for (const auto& t : coords_)
    if (t.coordinate < 0 || t.coordinate >= model.num_coordinates()) throw std::invalid_argument("IK: coordinate task index out of range");
  const Eigen::Index rows = 3 * static_cast<Eigen::Index>(markers_.size()) + static_cast<Eigen::Index>(coords_.size());
  const Eigen::Index n = static_cast<Eigen::Index>(free_.size());
  r_.resize(rows);
  r_trial_.resize(rows);
  J_.resize(rows, n);
  A_.resize(n, n);
  JtJ_.resize(n, n);
  g_.resize(n);
  delta_.resize(n);
  q_trial_.resize(model.num_coordinates());
  q_step_.resize(model.num_coordinates());
  used_.reserve(markers_.size());
}

// Weighted residuals of the tasks in use (unused rows stay zero); returns the cost r·r.
double MarkerIk::Residual(const Eigen::VectorXd& q, const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::VectorXd& r) {
  CalcBodyPoses(model_, ws_, q);
  CalcMarkerPositions(model_, ws_, p_);
  r.setZero();
  for (int k : used_) {
    const IkMarkerTask& t = markers_[static_cast<size_t>(k)];
    r.segment<3>(3 * k) = std::sqrt(t.weight) * (p_.col(t.marker) - targets.col(t.marker));
  }
  const Eigen::Index base = 3 * static_cast<Eigen::Index>(markers_.size());
  for (size_t c = 0; c < coords_.size(); ++c)
    r[base + static_cast<Eigen::Index>(c)] = std::sqrt(coords_[c].weight) * (q[coords_[c].coordinate] - coords_[c].value);
  return r.squaredNorm();
}

IkFrameResult MarkerIk::Solve(const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q_io) {
  if (targets.cols() != static_cast<Eigen::Index>(model_.markers.size())) throw std::invalid_argument("IK: targets need one column per model marker");
  if (q_io.size() != model_.num_coordinates()) throw std::invalid_argument("IK: q has the wrong size");
  IkFrameResult res;
  used_.clear();
  for (size_t k = 0; k < markers_.size(); ++k)
    if (markers_[k].weight > 0 && targets.col(markers_[k].marker).allFinite()) used_.push_back(static_cast<int>(k));
  res.markers_used = static_cast<int>(used_.size());
  Eigen::VectorXd& q = q_step_;
  q = q_io;
  auto clamp = [&](Eigen::VectorXd& v) {
    for (int c : free_) {
      const Coordinate& co = model_.coordinates[static_cast<size_t>(c)];
      if (co.clamped) v[c] = std::clamp(v[c], co.range_min, co.range_max);
    }
    ApplyCouplers(model_, v);
  };
  clamp(q);
  const Eigen::Index n = static_cast<Eigen::Index>(free_.size());
  double cost = Residual(q, targets, r_);
  if (res.markers_used == 0 && coords_.empty()) {
    res.status = Status::kInvalidInput;
  } else if (n > 0) {
    double mu = 1e-3;
    res.status = Status::kIterationLimit;
    for (int it = 0; it < options_.max_iterations; ++it) {
      res.iterations = it + 1;
      if (cost <= options_.cost_tolerance) {
        res.status = Status::kOk;
        break;
      }
      // Jacobian of the weighted residuals in the free coordinates, analytic: each marker's
      // ∂x/∂q_free (motion_jacobian.hpp), each coordinate task's ∂q_c/∂q_free through the couplers.
      // ws_ holds the poses at q: the last residual evaluated is that of the accepted step
      // (or of the start point).
      CalcMotionJacobians(model_, ws_, q, jac_);
      J_.setZero();
      for (int k : used_) {
        const IkMarkerTask& t = markers_[static_cast<size_t>(k)];
        const Marker& mk = model_.markers[static_cast<size_t>(t.marker)];
        CalcPointJacobian(jac_, mk.body, ws_.X_GB[static_cast<size_t>(mk.body)] * mk.location, point_jacobian_);
        J_.middleRows<3>(3 * k) = std::sqrt(t.weight) * point_jacobian_;
      }
      const Eigen::Index base = 3 * static_cast<Eigen::Index>(markers_.size());
      for (size_t c = 0; c < coords_.size(); ++c)
        J_.row(base + static_cast<Eigen::Index>(c)) = std::sqrt(coords_[c].weight) * jac_.dq.row(coords_[c].coordinate);
      g_.noalias() = J_.transpose() * r_;
      // JᵀJ once per Jacobian (each damping below starts from it), as column dot products:
      // for these sizes (3·markers x ~10) faster than a blocked product.
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j <= i; ++j) JtJ_(i, j) = JtJ_(j, i) = J_.col(i).dot(J_.col(j));
      // Projected steps: a clamped coordinate at its limit whose descent direction leaves the
      // range takes no part in the step (it would only be clamped back, and its share of the
      // damped solve would shorten and turn everyone else's step).
      for (Eigen::Index j = 0; j < n; ++j) {
        const int c = free_[static_cast<size_t>(j)];
        const Coordinate& co = model_.coordinates[static_cast<size_t>(c)];
        if (!co.clamped || !((q[c] <= co.range_min && g_[j] > 0) || (q[c] >= co.range_max && g_[j] < 0))) continue;
        JtJ_.row(j).setZero();
        JtJ_.col(j).setZero();
        JtJ_(j, j) = 1;
        g_[j] = 0;
      }
      bool accepted = false;
      for (int tries = 0; tries < 30 && !accepted; ++tries) {
        A_ = JtJ_;
        const double scale = A_.diagonal().maxCoeff();
        A_.diagonal() += mu * A_.diagonal() + Eigen::VectorXd::Constant(n, 1e-12 * (scale > 0 ? scale : 1.0));
        ldlt_.compute(A_);
        delta_ = ldlt_.solve(g_);
        delta_ = -delta_;
        // A step below the tolerance: converged. Testing its cost would only compare round-off
        // (and raising the damping on a "failed" test costs up to 30 more evaluations).
        const double step = delta_.cwiseAbs().maxCoeff();
        if (tries == 0 && step < options_.step_tolerance) {
          res.status = Status::kOk;
          accepted = true;
          break;
        }
        q_trial_ = q;
        for (Eigen::Index j = 0; j < n; ++j) q_trial_[free_[static_cast<size_t>(j)]] += delta_[j];
        clamp(q_trial_);
        const double trial = Residual(q_trial_, targets, r_trial_);
        if (trial < cost || (trial == cost && delta_.cwiseAbs().maxCoeff() == 0)) {
          double moved = 0;
          for (int c : free_) moved = std::max(moved, std::abs(q_trial_[c] - q[c]));
          q = q_trial_;
          r_ = r_trial_;
          cost = trial;
          mu = std::max(mu / 3, 1e-12);
          accepted = true;
          if (moved < options_.step_tolerance) res.status = Status::kOk;
        } else if (step < 1e4 * options_.step_tolerance) {
          // An undamped-size step that does not lower the cost this close to the optimum: the
          // cost's round-off floor (its relative change is ~1e-16 here), a minimum.
          res.status = Status::kOk;
          accepted = true;
        } else {
          mu *= 4;
        }
      }
      if (!accepted) {  // no descent at any damping: a (local) minimum to round-off
        res.status = Status::kOk;
        break;
      }
      if (res.status == Status::kOk) break;
    }
  } else {
    res.status = Status::kOk;
  }
  // Marker errors of the solution (unweighted), and the objective there.
  res.cost = Residual(q, targets, r_);
  for (int k : used_) {
    const int m = markers_[static_cast<size_t>(k)].marker;
    const double e = (p_.col(m) - targets.col(m)).norm();
    res.total_squared_error += e * e;
    if (e > res.max_error || res.worst_marker < 0) {
      res.max_error = e;
      res.worst_marker = m;
    }
  }
  if (res.markers_used > 0) res.rms_error = std::sqrt(res.total_squared_error / res.markers_used);
  q_io = q;
  return res;
}

}  // namespace msk
