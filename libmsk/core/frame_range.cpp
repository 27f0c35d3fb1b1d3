#include "msk/core/frame_range.hpp"

#include <cmath>
#include <stdexcept>

#include "msk/core/error.hpp"

namespace msk {
namespace {

// Times are compared within this, for the rounding of times written with few digits.
constexpr double kEps = 1e-9;

void CheckRange(const Eigen::Ref<const Eigen::VectorXd>& time, double t_start, double t_end) {
  const Eigen::Index n = time.size();
  if (!(std::isfinite(t_start) && std::isfinite(t_end) && t_end >= t_start))
    throw std::invalid_argument("time range [" + std::to_string(t_start) + ", " + std::to_string(t_end) + "] s is not an interval");
  if (n == 0 || t_start > time[n - 1] + kEps || t_end < time[0] - kEps)
    throw std::invalid_argument("time range [" + std::to_string(t_start) + ", " + std::to_string(t_end) + "] s is outside the data's [" +
                                (n ? std::to_string(time[0]) + ", " + std::to_string(time[n - 1]) : std::string("no frames")) + "] s");
}

}  // namespace

FrameRange SelectFrames(const Eigen::Ref<const Eigen::VectorXd>& time, double t_start, double t_end) {
  const int n = static_cast<int>(time.size());
  CheckRange(time, t_start, t_end);
  FrameRange r;
  while (r.first + 1 < n && time[r.first + 1] <= t_start + kEps) ++r.first;
  r.last = r.first;
  while (r.last + 1 < n && time[r.last + 1] <= t_end + kEps) ++r.last;
  return r;
}

FrameRange SelectFramesInside(const Eigen::Ref<const Eigen::VectorXd>& time, double t_start, double t_end) {
  const int n = static_cast<int>(time.size());
  CheckRange(time, t_start, t_end);
  FrameRange r{0, n - 1};
  while (r.first < n && time[r.first] < t_start - kEps) ++r.first;
  while (r.last >= 0 && time[r.last] > t_end + kEps) --r.last;
  if (r.size() <= 0) throw std::invalid_argument("no frame lies inside the time range");
  return r;
}

std::vector<int> FrameIndices(FrameRange range, int step) {
  if (step < 1) throw std::invalid_argument("a frame step must be at least 1");
  std::vector<int> frames;
  for (int k = range.first; k <= range.last; k += step) frames.push_back(k);
  return frames;
}

FrameRange SelectTimeRange(const Eigen::Ref<const Eigen::VectorXd>& time, const std::vector<double>& range, const std::string& file,
                           FrameRule rule) {
  if (range.empty()) return {0, static_cast<int>(time.size()) - 1};
  if (range.size() != 2 || !(range[1] >= range[0]))
    throw std::invalid_argument("--time-range takes a start and an end time, start <= end");
  try {
    return rule == FrameRule::kInside ? SelectFramesInside(time, range[0], range[1]) : SelectFrames(time, range[0], range[1]);
  } catch (const std::invalid_argument& e) {
    throw ParseError(file, e.what());
  }
}

}  // namespace msk
