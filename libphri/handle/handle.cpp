#include "phri/handle/handle.hpp"

namespace phri {

Wrench ShiftWrench(const Wrench& w, const Eigen::Vector3d& q) {
  Wrench out = w;
  out.torque = w.torque + (w.point - q).cross(w.force);
  out.point = q;
  return out;
}

}  // namespace phri
