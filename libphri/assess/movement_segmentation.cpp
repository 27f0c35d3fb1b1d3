#include "phri/assess/movement_segmentation.hpp"

#include <stdexcept>

namespace phri {

MovementSegment SegmentMovement(const Eigen::Ref<const Eigen::VectorXd>& speed, double start_threshold, double end_threshold) {
  MovementSegment s;
  if (speed.size() == 0) return s;
  Eigen::Index peak = 0;
  speed.maxCoeff(&peak);
  if (!(speed[peak] >= start_threshold)) return s;
  s.found = true;
  s.peak = static_cast<int>(peak);
  s.start = s.peak;
  while (s.start > 0 && speed[s.start - 1] >= start_threshold) --s.start;
  s.end = s.peak;
  while (s.end + 1 < speed.size() && speed[s.end + 1] >= end_threshold) ++s.end;
  return s;
}

Eigen::VectorXd PathSpeed(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& path) {
  const Eigen::Index n = t.size();
  if (path.rows() != n) throw std::invalid_argument("PathSpeed: path and times have different lengths");
  Eigen::VectorXd speed = Eigen::VectorXd::Zero(n);
  if (n < 2) return speed;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index a = k == 0 ? 0 : k - 1, b = k + 1 == n ? n - 1 : k + 1;
    speed[k] = (path.row(b) - path.row(a)).norm() / (t[b] - t[a]);
  }
  return speed;
}

}  // namespace phri
