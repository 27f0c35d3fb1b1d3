#include "msk/model/path_point.hpp"

namespace msk {

Eigen::Vector3d PathPointLocation(const PathPoint& p, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (p.type != PathPointType::kMoving) return p.location;
  Eigen::Vector3d r;
  for (int k = 0; k < 3; ++k) {
    const int c = p.location_coordinates[static_cast<size_t>(k)];
    r[k] = p.location_functions[static_cast<size_t>(k)].Value(c >= 0 ? q[c] : 0.0);
  }
  return r;
}

bool PathPointActive(const PathPoint& p, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (p.type != PathPointType::kConditional) return true;
  // OpenSim's ConditionalPathPoint is active within its range widened by 1e-5 at both ends: a
  // range written to fewer digits than its coordinate's (LAT2's −1.65806 against elv_angle's
  // −1.65806279) still holds at the coordinate's limit.
  constexpr double kRangeTolerance = 1e-5;
  const double v = q[p.coordinate];
  return v >= p.range_min - kRangeTolerance && v <= p.range_max + kRangeTolerance;
}

}  // namespace msk
