#include "msk/emg/grip_activation.hpp"

#include <algorithm>
#include <cmath>

#include "msk/emg/butterworth.hpp"
#include "msk/emg/linear_filter.hpp"

namespace msk {

Eigen::VectorXd GripActivationFromEmg(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const IntensityRange& fdp,
                                      const GripCalibrationOptions& o, double cutoff_hz) {
  const Eigen::Index n = x.size();
  const Eigen::VectorXd d = x.array() - x.mean();
  // Running sums of squares: the centred window [k − h, k + h] in O(1) per sample.
  Eigen::VectorXd cum(n + 1);
  cum[0] = 0;
  for (Eigen::Index k = 0; k < n; ++k) cum[k + 1] = cum[k] + d[k] * d[k];
  const Eigen::Index h = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::lround(o.rms_window * fs / 2)));
  Eigen::VectorXd ms(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index lo = std::max<Eigen::Index>(0, k - h), hi = std::min<Eigen::Index>(n, k + h);
    ms[k] = std::max(0.0, cum[hi] - cum[lo]) / static_cast<double>(hi - lo);
  }
  // The windows scatter by ~10 % of their RMS; the grip changes more slowly than that noise.
  if (cutoff_hz > 0 && n > 12) ms = FiltFilt(DesignButterworth(2, FilterBand::kLowPass, fs, cutoff_hz), ms);
  Eigen::VectorXd a(n);
  for (Eigen::Index k = 0; k < n; ++k) a[k] = std::clamp(fdp.Normalise(std::sqrt(std::max(0.0, ms[k]))), 0.0, 1.0);
  return a;
}

Eigen::VectorXd GripActivationFromForce(const Eigen::Ref<const Eigen::VectorXd>& force, const IntensityRange& range, const GripModel& model) {
  Eigen::VectorXd a(force.size());
  for (Eigen::Index k = 0; k < force.size(); ++k) a[k] = model.Activation(range.Normalise(force[k]));
  return a;
}

}  // namespace msk
