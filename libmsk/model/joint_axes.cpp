#include "msk/model/joint_axes.hpp"

#include <Eigen/Geometry>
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

}  // namespace msk
