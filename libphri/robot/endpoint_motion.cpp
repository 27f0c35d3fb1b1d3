#include "phri/robot/endpoint_motion.hpp"

#include <stdexcept>
#include <string>

#include "phri/robot/kinematics.hpp"

namespace phri {

FrameMotion ShiftFrameMotion(const FrameMotion& m, const Eigen::Vector3d& r) {
  FrameMotion out = m;
  out.v = m.v + m.w.cross(r);
  out.a = m.a + m.alpha.cross(r) + m.w.cross(m.w.cross(r));
  return out;
}

FrameMotion CalcEndpointMotion(const RobotModel& model, RobotWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a) {
  const int n = model.num_joints();
  if (v.size() != n || a.size() != n)
    throw std::invalid_argument("CalcEndpointMotion: v and a need " + std::to_string(n) + " entries");
  CalcRobotKinematics(model, ws, q);
  FrameMotion m;  // the base is fixed
  Eigen::Vector3d o_parent = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d o = ws.X_WB[i].translation();
    m = ShiftFrameMotion(m, o - o_parent);  // body i's origin as a point of the parent
    const Eigen::Vector3d z = ws.X_WB[i].linear() * model.joints[i].axis;
    if (model.joints[i].type == RobotJointType::kRevolute) {
      m.alpha += z * a[i] + m.w.cross(z * v[i]);
      m.w += z * v[i];
    } else {
      m.a += z * a[i] + 2.0 * m.w.cross(z * v[i]);
      m.v += z * v[i];
    }
    o_parent = o;
  }
  return ShiftFrameMotion(m, ws.X_WE.translation() - o_parent);
}

}  // namespace phri
