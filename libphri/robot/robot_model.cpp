#include "phri/robot/robot_model.hpp"

namespace phri {
namespace {
Eigen::Matrix3d Skew(const Eigen::Vector3d& c) {
  Eigen::Matrix3d S;
  S << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return S;
}
}  // namespace

int RobotModel::FindJoint(const std::string& n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

RobotWorkspace::RobotWorkspace(const RobotModel& m)
    : model(&m),
      X_WB(m.joints.size(), Transform::Identity()),
      v(m.joints.size(), Vector6d::Zero()),
      a(m.joints.size(), Vector6d::Zero()),
      f(m.joints.size(), Vector6d::Zero()),
      spatial_inertia(m.joints.size(), Matrix6d::Zero()),
      X_PB(m.joints.size(), Transform::Identity()),
      tau(Eigen::VectorXd::Zero(m.num_joints())) {
  // Spatial inertia about the body origin, angular part first [Featherstone 2008 eq 2.63]:
  // [ I_c + m c̃ c̃ᵀ   m c̃ ]
  // [ m c̃ᵀ           m 1 ]
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const auto& b = m.bodies[i];
    const Eigen::Matrix3d C = Skew(b.mass_center);
    Matrix6d& I = spatial_inertia[i];
    I.topLeftCorner<3, 3>() = b.inertia_about_mass_center + b.mass * C * C.transpose();
    I.topRightCorner<3, 3>() = b.mass * C;
    I.bottomLeftCorner<3, 3>() = b.mass * C.transpose();
    I.bottomRightCorner<3, 3>() = b.mass * Eigen::Matrix3d::Identity();
  }
}

}  // namespace phri
