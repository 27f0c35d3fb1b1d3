#include "msk/so/actuator_generalized_force.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "msk/model/coupler_jacobian.hpp"

namespace msk {

namespace {

// Step of the central differences: the error is O(h²) of the kinematics' curvature, ~1e-12
// relative, well below the printed digits of any comparison.
constexpr double kStep = 1e-6;

// The axial vector of a small rotation R ≈ I + [w]×.
Eigen::Vector3d Vee(const Eigen::Matrix3d& R) { return 0.5 * Eigen::Vector3d(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)); }

}  // namespace

ActuatorForceWorkspace::ActuatorForceWorkspace(const Model& model)
    : at(model), plus(model), minus(model), q_plus(model.num_coordinates()), q_minus(model.num_coordinates()) {}

void CalcActuatorGeneralizedForce(const Model& model, const Actuator& a, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::vector<int>& independent, ActuatorForceWorkspace& ws, Eigen::Ref<Eigen::VectorXd> g) {
  const Eigen::Index ni = static_cast<Eigen::Index>(independent.size());
  g.setZero();
  if (a.type == ActuatorType::kCoordinate) {
    // τ_ind = Jᵀ e_c: a force on a dependent coordinate reaches the independent ones through
    // its coupler, one on a locked coordinate reaches none.
    ws.coupler_jacobian.resize(model.num_coordinates(), ni);
    CalcCouplerJacobian(model, q, independent, ws.coupler_jacobian);
    g = ws.coupler_jacobian.row(a.coordinate).transpose();
    return;
  }
  if (a.type == ActuatorType::kPath)
    throw std::invalid_argument("PathActuator '" + a.name + "': its path tension is not part of static optimisation yet");
  CalcBodyPoses(model, ws.at, q);
  // Point actuator: the body point under the force and the force's direction, in ground.
  Eigen::Vector3d p_B = a.point, dir_G = a.direction, axis_G = a.axis;
  if (a.type == ActuatorType::kPoint) {
    const Transform& X_GB = ws.at.X_GB[static_cast<size_t>(a.body)];
    if (a.point_is_global) p_B = X_GB.inverse() * a.point;  // the material point now at that place
    if (!a.force_is_global) dir_G = X_GB.linear() * a.direction;
  } else if (!a.torque_is_global) {
    axis_G = ws.at.X_GB[static_cast<size_t>(a.body_a)].linear() * a.axis;
  }
  for (Eigen::Index k = 0; k < ni; ++k) {
    const int c = independent[static_cast<size_t>(k)];
    ws.q_plus = q, ws.q_minus = q;
    ws.q_plus[c] += kStep, ws.q_minus[c] -= kStep;
    ApplyCouplers(model, ws.q_plus);
    ApplyCouplers(model, ws.q_minus);
    CalcBodyPoses(model, ws.plus, ws.q_plus);
    CalcBodyPoses(model, ws.minus, ws.q_minus);
    if (a.type == ActuatorType::kPoint) {
      const size_t b = static_cast<size_t>(a.body);
      const Eigen::Vector3d dp = (ws.plus.X_GB[b] * p_B - ws.minus.X_GB[b] * p_B) / (2 * kStep);
      g[k] = dp.dot(dir_G);
    } else {
      auto omega = [&](int body) -> Eigen::Vector3d {  // ∂ω/∂u_k in ground: R₊ R₋ᵀ ≈ I + 2h [ω]×
        const size_t b = static_cast<size_t>(body);
        return Vee(ws.plus.X_GB[b].linear() * ws.minus.X_GB[b].linear().transpose()) / (2 * kStep);
      };
      g[k] = (omega(a.body_a) - omega(a.body_b)).dot(axis_G);
    }
  }
}

}  // namespace msk
