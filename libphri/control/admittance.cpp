#include "phri/control/admittance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "phri/robot/kinematics.hpp"

namespace phri {

AdmittanceController::AdmittanceController(const RobotModel& model, const AdmittanceParameters& params)
    : model_(model), params_(params), ws_(model), J_(6, model.num_joints()) {
  if (!(params.dt > 0)) throw std::invalid_argument("admittance: dt must be positive");
  if (!(params.lambda > 0)) throw std::invalid_argument("admittance: lambda must be positive");
  if (!(params.velocity_fraction > 0)) throw std::invalid_argument("admittance: velocity_fraction must be positive");
}

AdmittanceStep AdmittanceController::Step(const Eigen::Ref<const Eigen::VectorXd>& q, const Vector6d& F_W,
                                          Eigen::Ref<Eigen::VectorXd> qdot, Eigen::Ref<Eigen::VectorXd> q_next) {
  const int n = model_.num_joints();
  if (q.size() != n || qdot.size() != n || q_next.size() != n)
    throw std::invalid_argument("admittance: q, qdot and q_next need " + std::to_string(n) + " entries");
  AdmittanceStep info;
  xdot_desired_.noalias() = params_.gain * F_W;  // eq 3.1
  CalcRobotKinematics(model_, ws_, q);
  CalcEndpointJacobian(model_, ws_, J_);
  CalcDampedLeastSquares(J_, xdot_desired_, params_.lambda, qdot);  // eq 3.2
  // Velocity limits: one common scale keeps the endpoint moving in the commanded direction.
  double worst = 1;
  for (int i = 0; i < n; ++i) {
    const double vmax = params_.velocity_fraction * model_.joints[i].velocity_limit;
    if (vmax > 0) worst = std::max(worst, std::abs(qdot[i]) / vmax);
  }
  if (worst > 1) {
    qdot /= worst;
    info.velocity_limited = true;
  }
  // Position limits: a joint that would pass its limit within this step stops on it.
  for (int i = 0; i < n; ++i) {
    const RobotJoint& j = model_.joints[i];
    if (!(j.upper > j.lower)) continue;  // continuous joint
    const double next = q[i] + params_.dt * qdot[i];
    if (next > j.upper) {
      qdot[i] = std::max(0.0, (j.upper - q[i]) / params_.dt);  // never further out if already past it
      info.position_limited = true;
    } else if (next < j.lower) {
      qdot[i] = std::min(0.0, (j.lower - q[i]) / params_.dt);
      info.position_limited = true;
    }
  }
  q_next = q + params_.dt * qdot;
  xdot_achieved_.noalias() = J_ * qdot;
  return info;
}

Eigen::MatrixXd SimulateAdmittance(const RobotModel& model, const AdmittanceParameters& params,
                                   const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::MatrixXd>& wrenches,
                                   std::vector<AdmittanceStep>* steps) {
  if (wrenches.cols() != 6) throw std::invalid_argument("SimulateAdmittance: wrenches must have 6 columns (fx fy fz tx ty tz)");
  const int n = model.num_joints();
  AdmittanceController controller(model, params);
  Eigen::MatrixXd Q(wrenches.rows() + 1, n);
  Q.row(0) = q0.transpose();
  Eigen::VectorXd q = q0, qdot(n), q_next(n);
  if (steps) steps->clear();
  for (Eigen::Index k = 0; k < wrenches.rows(); ++k) {
    const AdmittanceStep s = controller.Step(q, wrenches.row(k).transpose(), qdot, q_next);
    if (steps) steps->push_back(s);
    q = q_next;
    Q.row(k + 1) = q.transpose();
  }
  return Q;
}

}  // namespace phri
