#include "msk/so/actuator_generalized_force.hpp"

#include <stdexcept>
#include <string>

namespace msk {

ActuatorForceWorkspace::ActuatorForceWorkspace(const Model& model, std::vector<int> independent)
    : kinematics(model), jacobians(model, std::move(independent)), point_jacobian(3, static_cast<Eigen::Index>(jacobians.independent.size())) {}

void UpdateActuatorKinematics(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, ActuatorForceWorkspace& ws) {
  CalcBodyPoses(model, ws.kinematics, q);
  CalcMotionJacobians(model, ws.kinematics, q, ws.jacobians);
}

void CalcActuatorGeneralizedForce(const Actuator& a, ActuatorForceWorkspace& ws, Eigen::Ref<Eigen::VectorXd> g) {
  const MotionJacobianWorkspace& J = ws.jacobians;
  switch (a.type) {
    case ActuatorType::kCoordinate:
      g = J.dq.row(a.coordinate).transpose();  // τ_ind = (∂q/∂q_ind)ᵀ e_c
      return;
    case ActuatorType::kPoint: {
      const Transform& X_GB = ws.kinematics.X_GB[static_cast<size_t>(a.body)];
      // The body point under the force (a point given in ground: the material point now there)
      // and the force's direction in ground.
      const Eigen::Vector3d p_G = a.point_is_global ? a.point : Eigen::Vector3d(X_GB * a.point);
      const Eigen::Vector3d dir_G = a.force_is_global ? a.direction : Eigen::Vector3d(X_GB.linear() * a.direction);
      CalcPointJacobian(J, a.body, p_G, ws.point_jacobian);
      g.noalias() = ws.point_jacobian.transpose() * dir_G;
      return;
    }
    case ActuatorType::kTorque: {
      const Eigen::Vector3d axis_G =
          a.torque_is_global ? a.axis : Eigen::Vector3d(ws.kinematics.X_GB[static_cast<size_t>(a.body_a)].linear() * a.axis);
      // W_b: the body's angular velocity per unit independent coordinate, in ground.
      g.noalias() = (J.W[static_cast<size_t>(a.body_a)] - J.W[static_cast<size_t>(a.body_b)]).transpose() * axis_G;
      return;
    }
    case ActuatorType::kPath:
      throw std::invalid_argument("PathActuator '" + a.name + "': its path tension is not part of static optimisation yet");
  }
}

}  // namespace msk
