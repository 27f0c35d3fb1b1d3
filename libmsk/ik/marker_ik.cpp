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

IkProblem::IkProblem(const Model& model, std::vector<IkMarkerTask> markers, std::vector<IkCoordinateTask> coordinates, IkOptions options)
    : model_(&model), markers_(std::move(markers)), coords_(std::move(coordinates)), options_(std::move(options)), free_(FreeCoordinates(model, options_)) {
  for (const auto& t : markers_)
    if (t.marker < 0 || t.marker >= static_cast<int>(model.markers.size())) throw std::invalid_argument("IK: marker task index out of range");
  for (const auto& t : coords_)
    if (t.coordinate < 0 || t.coordinate >= model.num_coordinates()) throw std::invalid_argument("IK: coordinate task index out of range");
}

IkWorkspace::IkWorkspace(const IkProblem& problem)
    : problem(&problem),
      kinematics(problem.model()),
      jacobians(problem.model(), problem.free_coordinates()),
      point_jacobian(3, static_cast<Eigen::Index>(problem.free_coordinates().size())),
      markers(3, static_cast<Eigen::Index>(problem.model().markers.size())),
      ldlt(static_cast<Eigen::Index>(problem.free_coordinates().size())) {
  for (const IkCoordinateTask& t : problem.coordinate_tasks()) coordinate_values.push_back(t.value);
  const Eigen::Index rows = problem.num_residuals(), n = static_cast<Eigen::Index>(problem.free_coordinates().size());
  const Eigen::Index nq = problem.model().num_coordinates();
  r.resize(rows);
  r_trial.resize(rows);
  J.resize(rows, n);
  A.resize(n, n);
  JtJ.resize(n, n);
  g.resize(n);
  delta.resize(n);
  q_trial.resize(nq);
  q_step.resize(nq);
  used.reserve(problem.marker_tasks().size());
}

namespace {

// Weighted residuals of the tasks in use (unused rows stay zero); returns the cost r·r.
double Residual(const IkProblem& problem, IkWorkspace& ws, const Eigen::VectorXd& q, const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                Eigen::VectorXd& r) {
  const Model& model = problem.model();
  CalcBodyPoses(model, ws.kinematics, q);
  CalcMarkerPositions(model, ws.kinematics, ws.markers);
  r.setZero();
  for (int k : ws.used) {
    const IkMarkerTask& t = problem.marker_tasks()[static_cast<size_t>(k)];
    r.segment<3>(3 * k) = std::sqrt(t.weight) * (ws.markers.col(t.marker) - targets.col(t.marker));
  }
  const std::vector<IkCoordinateTask>& coords = problem.coordinate_tasks();
  const Eigen::Index base = 3 * static_cast<Eigen::Index>(problem.marker_tasks().size());
  for (size_t c = 0; c < coords.size(); ++c)
    r[base + static_cast<Eigen::Index>(c)] = std::sqrt(coords[c].weight) * (q[coords[c].coordinate] - ws.coordinate_values[c]);
  return r.squaredNorm();
}

}  // namespace

IkFrameResult SolveIk(const IkProblem& problem, IkWorkspace& ws, const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q_io) {
  const Model& model = problem.model();
  const std::vector<IkMarkerTask>& tasks = problem.marker_tasks();
  const std::vector<IkCoordinateTask>& coords = problem.coordinate_tasks();
  const IkOptions& options = problem.options();
  const std::vector<int>& free = problem.free_coordinates();
  if (ws.problem != &problem)
    throw std::invalid_argument("IK: the workspace was made for another problem");
  if (targets.cols() != static_cast<Eigen::Index>(model.markers.size())) throw std::invalid_argument("IK: targets need one column per model marker");
  if (q_io.size() != model.num_coordinates()) throw std::invalid_argument("IK: q has the wrong size");
  IkFrameResult res;
  ws.used.clear();
  for (size_t k = 0; k < tasks.size(); ++k)
    if (tasks[k].weight > 0 && targets.col(tasks[k].marker).allFinite()) ws.used.push_back(static_cast<int>(k));
  res.markers_used = static_cast<int>(ws.used.size());
  Eigen::VectorXd& q = ws.q_step;
  q = q_io;
  auto clamp = [&](Eigen::VectorXd& v) {
    for (int c : free) {
      const Coordinate& co = model.coordinates[static_cast<size_t>(c)];
      if (options.clamp && co.clamped) v[c] = std::clamp(v[c], co.range_min, co.range_max);
    }
    ApplyCouplers(model, v);
  };
  clamp(q);
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());
  double cost = Residual(problem, ws, q, targets, ws.r);
  if (res.markers_used == 0 && coords.empty()) {
    res.status = Status::kInvalidInput;
  } else if (n > 0) {
    double mu = 1e-3;
    res.status = Status::kIterationLimit;
    for (int it = 0; it < options.max_iterations; ++it) {
      res.iterations = it + 1;
      if (cost <= options.cost_tolerance) {
        res.status = Status::kOk;
        break;
      }
      // Jacobian of the weighted residuals in the free coordinates, analytic: each marker's
      // ∂x/∂q_free (motion_jacobian.hpp), each coordinate task's ∂q_c/∂q_free through the couplers.
      // ws.kinematics holds the poses at q: the last residual evaluated is that of the accepted step
      // (or of the start point).
      CalcMotionJacobians(model, ws.kinematics, q, ws.jacobians);
      ws.J.setZero();
      for (int k : ws.used) {
        const IkMarkerTask& t = tasks[static_cast<size_t>(k)];
        const Marker& mk = model.markers[static_cast<size_t>(t.marker)];
        CalcPointJacobian(ws.jacobians, mk.body, ws.kinematics.X_GB[static_cast<size_t>(mk.body)] * mk.location, ws.point_jacobian);
        ws.J.middleRows<3>(3 * k) = std::sqrt(t.weight) * ws.point_jacobian;
      }
      const Eigen::Index base = 3 * static_cast<Eigen::Index>(tasks.size());
      for (size_t c = 0; c < coords.size(); ++c)
        ws.J.row(base + static_cast<Eigen::Index>(c)) = std::sqrt(coords[c].weight) * ws.jacobians.dq.row(coords[c].coordinate);
      ws.g.noalias() = ws.J.transpose() * ws.r;
      // JᵀJ once per Jacobian (each damping below starts from it), as column dot products:
      // for these sizes (3·markers x ~10) faster than a blocked product.
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j <= i; ++j) ws.JtJ(i, j) = ws.JtJ(j, i) = ws.J.col(i).dot(ws.J.col(j));
      // Projected steps: a clamped coordinate at its limit whose descent direction leaves the
      // range takes no part in the step (it would only be clamped back, and its share of the
      // damped solve would shorten and turn everyone else's step).
      for (Eigen::Index j = 0; j < n; ++j) {
        const int c = free[static_cast<size_t>(j)];
        const Coordinate& co = model.coordinates[static_cast<size_t>(c)];
        if (!options.clamp || !co.clamped || !((q[c] <= co.range_min && ws.g[j] > 0) || (q[c] >= co.range_max && ws.g[j] < 0))) continue;
        ws.JtJ.row(j).setZero();
        ws.JtJ.col(j).setZero();
        ws.JtJ(j, j) = 1;
        ws.g[j] = 0;
      }
      bool accepted = false;
      for (int tries = 0; tries < 30 && !accepted; ++tries) {
        ws.A = ws.JtJ;
        const double scale = ws.A.diagonal().maxCoeff();
        ws.A.diagonal() += mu * ws.A.diagonal() + Eigen::VectorXd::Constant(n, 1e-12 * (scale > 0 ? scale : 1.0));
        ws.ldlt.compute(ws.A);
        ws.delta = ws.ldlt.solve(ws.g);
        ws.delta = -ws.delta;
        // A step below the tolerance: converged. Testing its cost would only compare round-off
        // (and raising the damping on a "failed" test costs up to 30 more evaluations).
        const double step = ws.delta.cwiseAbs().maxCoeff();
        if (tries == 0 && step < options.step_tolerance) {
          res.status = Status::kOk;
          accepted = true;
          break;
        }
        ws.q_trial = q;
        for (Eigen::Index j = 0; j < n; ++j) ws.q_trial[free[static_cast<size_t>(j)]] += ws.delta[j];
        clamp(ws.q_trial);
        const double trial = Residual(problem, ws, ws.q_trial, targets, ws.r_trial);
        if (trial < cost || (trial == cost && ws.delta.cwiseAbs().maxCoeff() == 0)) {
          double moved = 0;
          for (int c : free) moved = std::max(moved, std::abs(ws.q_trial[c] - q[c]));
          q = ws.q_trial;
          ws.r = ws.r_trial;
          cost = trial;
          mu = std::max(mu / 3, 1e-12);
          accepted = true;
          if (moved < options.step_tolerance) res.status = Status::kOk;
        } else if (step < 1e4 * options.step_tolerance) {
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
  res.cost = Residual(problem, ws, q, targets, ws.r);
  for (int k : ws.used) {
    const int m = tasks[static_cast<size_t>(k)].marker;
    const double e = (ws.markers.col(m) - targets.col(m)).norm();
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
