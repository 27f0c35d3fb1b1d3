#include "msk/emg/envelope.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "msk/emg/linear_filter.hpp"

namespace msk {

Eigen::VectorXd Rectify(const Eigen::Ref<const Eigen::VectorXd>& x) { return x.cwiseAbs(); }

Eigen::VectorXd LinearEnvelope(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const EnvelopeSettings& s) {
  const TransferFunction lp = DesignButterworth(s.order, FilterBand::kLowPass, fs, s.cutoff_hz);
  return FiltFilt(lp, Rectify(x));
}

SampleRange TrimEnds(int n, double fs, double seconds) {
  const int drop = static_cast<int>(std::lround(seconds * fs));
  if (2 * drop >= n)
    throw std::invalid_argument("trimming " + std::to_string(seconds) + " s at each end of " + std::to_string(n / fs) +
                                " s of signal leaves nothing");
  return {drop, n - 2 * drop};
}

RmsWindows SlidingRms(const Eigen::Ref<const Eigen::VectorXd>& x, int window, int hop) {
  if (window < 1 || hop < 1) throw std::invalid_argument("RMS: window and hop must be at least one sample");
  const Eigen::Index n = x.size();
  const Eigen::Index count = n < window ? 0 : (n - window) / hop + 1;
  RmsWindows out;
  out.start.resize(count);
  out.rms.resize(count);
  for (Eigen::Index w = 0; w < count; ++w) {
    const Eigen::Index s = w * hop;
    out.start[w] = static_cast<int>(s);
    out.rms[w] = std::sqrt(x.segment(s, window).squaredNorm() / window);
  }
  return out;
}

}  // namespace msk
