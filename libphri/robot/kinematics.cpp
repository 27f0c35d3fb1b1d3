#include "phri/robot/kinematics.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace phri {
namespace {

void CheckSize(const char* what, Eigen::Index got, int expected) {
  if (got != expected)
    throw std::invalid_argument(std::string(what) + " has size " + std::to_string(got) + ", expected " + std::to_string(expected));
}

// Pose of body i in its parent at joint value q.
Transform JointMotion(const RobotJoint& j, double q) {
  Transform X_JB = Transform::Identity();
  if (j.type == RobotJointType::kRevolute)
    X_JB.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  else
    X_JB.translation() = q * j.axis;
  return j.X_PJ * X_JB;
}

// Spatial motion cross product v ×m u, angular part first [Featherstone 2008 eq 2.31].
Vector6d CrossMotion(const Vector6d& v, const Vector6d& u) {
  Vector6d r;
  r.head<3>() = v.head<3>().cross(u.head<3>());
  r.tail<3>() = v.head<3>().cross(u.tail<3>()) + v.tail<3>().cross(u.head<3>());
  return r;
}

// Spatial force cross product v ×f f [Featherstone 2008 eq 2.32].
Vector6d CrossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d r;
  r.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  r.tail<3>() = v.head<3>().cross(f.tail<3>());
  return r;
}

// Motion vector of the parent expressed in the child: ^B X_P m, with X_PB = (R, p).
Vector6d MotionToChild(const Transform& X_PB, const Vector6d& m) {
  const Eigen::Matrix3d Rt = X_PB.linear().transpose();
  Vector6d r;
  r.head<3>() = Rt * m.head<3>();
  r.tail<3>() = Rt * (m.tail<3>() - X_PB.translation().cross(m.head<3>()));
  return r;
}

// Force vector of the child expressed in the parent: ^P X_B^* f.
Vector6d ForceToParent(const Transform& X_PB, const Vector6d& f) {
  const Eigen::Matrix3d& R = X_PB.linear();
  Vector6d r;
  r.tail<3>() = R * f.tail<3>();
  r.head<3>() = R * f.head<3>() + X_PB.translation().cross(r.tail<3>());
  return r;
}

Vector6d MotionSubspace(const RobotJoint& j) {
  Vector6d s = Vector6d::Zero();
  if (j.type == RobotJointType::kRevolute) s.head<3>() = j.axis;
  else s.tail<3>() = j.axis;
  return s;
}

}  // namespace

void CalcRobotKinematics(const RobotModel& model, RobotWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (ws.model != &model) throw std::invalid_argument("CalcRobotKinematics: the workspace was made for another model");
  CheckSize("q", q.size(), model.num_joints());
  Transform X_WP = Transform::Identity();
  for (int i = 0; i < model.num_joints(); ++i) {
    ws.X_PB[i] = JointMotion(model.joints[i], q[i]);
    ws.X_WB[i] = X_WP * ws.X_PB[i];
    X_WP = ws.X_WB[i];
  }
  ws.X_WE = X_WP * model.X_BE;
}

void CalcEndpointJacobian(const RobotModel& model, const RobotWorkspace& ws, Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  CheckSize("Jacobian columns", J.cols(), model.num_joints());
  const Eigen::Vector3d p_WE = ws.X_WE.translation();
  for (int i = 0; i < model.num_joints(); ++i) {
    const Eigen::Vector3d axis_W = ws.X_WB[i].linear() * model.joints[i].axis;
    if (model.joints[i].type == RobotJointType::kRevolute) {
      J.col(i).head<3>() = axis_W.cross(p_WE - ws.X_WB[i].translation());
      J.col(i).tail<3>() = axis_W;
    } else {
      J.col(i).head<3>() = axis_W;
      J.col(i).tail<3>().setZero();
    }
  }
}

void CalcDampedLeastSquares(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J, const Vector6d& xdot,
                            double lambda, Eigen::Ref<Eigen::VectorXd> qdot) {
  CheckSize("qdot", qdot.size(), static_cast<int>(J.cols()));
  // thesis eq 3.2: J* = Jᵀ (J Jᵀ + λ² I)⁻¹; the 6 x 6 system is symmetric positive definite for λ > 0.
  Matrix6d A = J * J.transpose();
  A.diagonal().array() += lambda * lambda;
  const Vector6d y = A.ldlt().solve(xdot);
  qdot.noalias() = J.transpose() * y;
}

const Eigen::VectorXd& CalcInverseDynamics(const RobotModel& model, RobotWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a) {
  CheckSize("v", v.size(), model.num_joints());
  CheckSize("a", a.size(), model.num_joints());
  CalcRobotKinematics(model, ws, q);
  const int n = model.num_joints();
  // Gravity enters as an upward acceleration of the base [Featherstone 2008 §5.3].
  Vector6d v_parent = Vector6d::Zero(), a_parent = Vector6d::Zero();
  a_parent.tail<3>() = -model.gravity;
  for (int i = 0; i < n; ++i) {  // outward pass, Table 5.1
    const Vector6d S = MotionSubspace(model.joints[i]);
    ws.v[i] = MotionToChild(ws.X_PB[i], v_parent) + S * v[i];
    ws.a[i] = MotionToChild(ws.X_PB[i], a_parent) + S * a[i] + CrossMotion(ws.v[i], S * v[i]);
    ws.f[i] = ws.spatial_inertia[i] * ws.a[i] + CrossForce(ws.v[i], ws.spatial_inertia[i] * ws.v[i]);
    v_parent = ws.v[i];
    a_parent = ws.a[i];
  }
  for (int i = n - 1; i >= 0; --i) {  // inward pass
    ws.tau[i] = MotionSubspace(model.joints[i]).dot(ws.f[i]);
    if (i > 0) ws.f[i - 1] += ForceToParent(ws.X_PB[i], ws.f[i]);
  }
  return ws.tau;
}

}  // namespace phri
