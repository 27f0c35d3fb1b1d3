#include "msk/core/frame_range.hpp"

#include <cmath>
#include <stdexcept>

namespace msk {

FrameRange SelectFrames(const Eigen::Ref<const Eigen::VectorXd>& time, double t_start, double t_end) {
  const int n = static_cast<int>(time.size());
  if (!(std::isfinite(t_start) && std::isfinite(t_end) && t_end >= t_start))
    throw std::invalid_argument("time range [" + std::to_string(t_start) + ", " + std::to_string(t_end) + "] s is not an interval");
  constexpr double kEps = 1e-9;
  if (n == 0 || t_start > time[n - 1] + kEps || t_end < time[0] - kEps)
    throw std::invalid_argument("time range [" + std::to_string(t_start) + ", " + std::to_string(t_end) + "] s is outside the data's [" +
                                (n ? std::to_string(time[0]) + ", " + std::to_string(time[n - 1]) : std::string("no frames")) + "] s");
  FrameRange r;
  while (r.first + 1 < n && time[r.first + 1] <= t_start + kEps) ++r.first;
  r.last = r.first;
  while (r.last + 1 < n && time[r.last + 1] <= t_end + kEps) ++r.last;
  return r;
}

}  // namespace msk
