#include "trial/hand_grip.hpp"

namespace trial {

std::vector<Eigen::Vector3d> GripPoints(const msk::Model& arm, int handle_marker, bool firm) {
  const Eigen::Vector3d p = arm.markers[static_cast<size_t>(handle_marker)].location;
  if (!firm) return {p};
  return {p, p + Eigen::Vector3d(0.05, 0, 0), p + Eigen::Vector3d(0, 0.05, 0)};
}

std::vector<int> AddGripMarkers(msk::Model& arm, int hand_body, const std::vector<Eigen::Vector3d>& points, const std::string& prefix) {
  std::vector<int> out;
  for (size_t i = 0; i < points.size(); ++i) {
    msk::Marker m;
    m.name = prefix + std::to_string(i);
    m.body = hand_body;
    m.location = points[i];
    arm.markers.push_back(m);
    out.push_back(static_cast<int>(arm.markers.size()) - 1);
  }
  return out;
}

}  // namespace trial
