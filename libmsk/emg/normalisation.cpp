#include "msk/emg/normalisation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace msk {

IntensityRange IntensityRangeOf(const std::vector<RmsTrace>& trials, double rest_from, double rest_to) {
  IntensityRange r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const double eps = 1e-9;  // window edges computed as k·hop
  for (const RmsTrace& t : trials) {
    if (t.start.size() != t.rms.size() || t.end.size() != t.rms.size())
      throw std::invalid_argument("normalisation: window starts, ends and RMS differ in length");
    for (Eigen::Index w = 0; w < t.rms.size(); ++w) {
      r.max = std::max(r.max, t.rms[w]);
      if (t.start[w] >= rest_from - eps && t.end[w] <= rest_to + eps) r.min = std::min(r.min, t.rms[w]);
    }
  }
  if (!std::isfinite(r.min))
    throw std::invalid_argument("normalisation: no RMS window lies inside the rest interval [" + std::to_string(rest_from) + ", " +
                                std::to_string(rest_to) + "] s");
  if (!(r.max > r.min)) throw std::invalid_argument("normalisation: the intensity range is empty (flat signal?)");
  return r;
}

}  // namespace msk
