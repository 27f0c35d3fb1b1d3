#include "msk/model/joint_axes.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>
#include <cmath>
#include <stdexcept>

namespace msk {

bool AxesIndependent(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Simbody's own test (MobilizedBodyImpl.h, FunctionBasedImpl) is on the cross products; the
  // determinant also refuses three coplanar axes, which would make its rotation singular.
  const double tol = 1e-5;
  if (!(a.cross(b).norm() > tol && a.cross(c).norm() > tol && b.cross(c).norm() > tol)) return false;
  Eigen::Matrix3d A;
  A << a, b, c;
  return std::abs(A.determinant()) > 1e-9;
}

std::array<Eigen::Vector3d, 6> IndependentJointAxes(const Joint& joint) {
  std::array<Eigen::Vector3d, 6> axes;
  for (int k = 0; k < 6; ++k) axes[k] = joint.axes[k].axis;
  for (int base = 0; base < 6; base += 3) {
    Eigen::Vector3d* t = &axes[base];
    if (AxesIndependent(t[0], t[1], t[2])) continue;
    for (int k = 0; k < 3; ++k) {
      const TransformAxis& axis = joint.axes[base + k];
      const bool unused = axis.coordinate < 0 && axis.function.kind() == Function::Kind::kConstant && axis.function.Value(0) == 0.0;
      if (!unused) continue;
      // Normal to the other two, or any direction normal to one of them if they are parallel.
      const Eigen::Vector3d& a = t[(k + 1) % 3];
      const Eigen::Vector3d& b = t[(k + 2) % 3];
      Eigen::Vector3d n = a.cross(b);
      if (n.norm() < 1e-5) n = a.unitOrthogonal();
      t[k] = n.normalized();
      if (AxesIndependent(t[0], t[1], t[2])) break;
    }
    if (!AxesIndependent(t[0], t[1], t[2]))
      throw std::invalid_argument("joint '" + joint.name + "': its " + (base ? "translation" : "rotation") +
                                  " axes are parallel or coplanar (need |a × b| > 1e-5 between every two that move)");
  }
  return axes;
}

std::array<TransformAxis, 6> StandardJointAxes(JointType type, const std::vector<int>& coordinates) {
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(), ez = Eigen::Vector3d::UnitZ();
  std::array<TransformAxis, 6> axes = {TransformAxis{ex}, TransformAxis{ey}, TransformAxis{ez}, TransformAxis{ex}, TransformAxis{ey}, TransformAxis{ez}};
  size_t expected = 0;
  auto use = [&](int axis, const Eigen::Vector3d& dir, size_t k) {
    axes[static_cast<size_t>(axis)].axis = dir;
    axes[static_cast<size_t>(axis)].coordinate = k < coordinates.size() ? coordinates[k] : -1;
    axes[static_cast<size_t>(axis)].function = Function::Linear(1.0, 0.0);
    expected = std::max(expected, k + 1);
  };
  switch (type) {
    case JointType::kWeld:
    case JointType::kCustom: break;
    case JointType::kPin: use(0, ez, 0), axes[1].axis = ex, axes[2].axis = ey; break;
    case JointType::kSlider: use(3, ex, 0); break;
    case JointType::kUniversal: use(0, ex, 0), use(1, ey, 1); break;
    case JointType::kGimbal:
    case JointType::kBall: use(0, ex, 0), use(1, ey, 1), use(2, ez, 2); break;
    case JointType::kFree: use(0, ex, 0), use(1, ey, 1), use(2, ez, 2), use(3, ex, 3), use(4, ey, 4), use(5, ez, 5); break;
    case JointType::kPlanar: use(0, ez, 0), axes[1].axis = ex, axes[2].axis = ey, use(3, ex, 1), use(4, ey, 2); break;
  }
  if (type != JointType::kCustom && coordinates.size() != expected)
    throw std::invalid_argument(std::string(to_string(type)) + " has " + std::to_string(coordinates.size()) + " coordinates; expected " +
                                std::to_string(expected));
  return axes;
}

bool HasStandardAxes(const Joint& joint) {
  if (joint.type == JointType::kCustom) return false;
  std::array<TransformAxis, 6> standard;
  try {
    standard = StandardJointAxes(joint.type, joint.coordinates);
  } catch (const std::invalid_argument&) {
    return false;
  }
  for (size_t k = 0; k < 6; ++k) {
    const TransformAxis &a = joint.axes[k], &b = standard[k];
    if (a.coordinate != b.coordinate || a.axis != b.axis) return false;
    const bool same = b.coordinate >= 0 ? a.function.IsIdentity() : a.function.kind() == Function::Kind::kConstant && a.function.intercept() == 0.0;
    if (!same) return false;
  }
  return true;
}

}  // namespace msk
