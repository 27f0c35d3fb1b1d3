#include "msk/id/residual_cutoff.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "msk/id/coordinate_smoothing.hpp"

namespace msk {

ResidualCutoff ChooseCutoffByResidual(const Eigen::Ref<const Eigen::VectorXd>& x, double dt, const ResidualCutoffOptions& o) {
  if (!(dt > 0)) throw std::invalid_argument("residual analysis: sample interval must be positive");
  const Eigen::Index n = x.size();
  const double fs = 1 / dt;
  if (!(o.f_min > 0 && o.f_step > 0 && o.noise_from < o.noise_to && o.noise_to < 0.5 && o.f_min < o.noise_from * fs))
    throw std::invalid_argument("residual analysis: needs 0 < f_min < noise_from·fs < noise_to·fs < fs/2 and a positive step");
  const int pad = static_cast<int>(n / 2);
  const Eigen::VectorXd padded = OddPad(x, pad);
  std::vector<double> f, r;
  for (double fc = o.f_min; fc <= o.noise_to * fs + 1e-9; fc += o.f_step) {
    const Eigen::VectorXd y = OpenSimLowpassIir(padded, dt, fc).segment(pad, n);
    f.push_back(fc);
    r.push_back(std::sqrt((x - y).squaredNorm() / static_cast<double>(n)));
  }
  // Least-squares line r = a + b f over the noise-only band.
  double sf = 0, sr = 0, sff = 0, sfr = 0;
  int m = 0;
  for (size_t k = 0; k < f.size(); ++k)
    if (f[k] >= o.noise_from * fs) {
      sf += f[k], sr += r[k], sff += f[k] * f[k], sfr += f[k] * r[k];
      ++m;
    }
  const double b = (m * sfr - sf * sr) / (m * sff - sf * sf), a = (sr - b * sf) / m;
  ResidualCutoff out{o.f_min, a};
  for (size_t k = 0; k < f.size(); ++k)
    if (r[k] <= a) {
      out.cutoff_hz = f[k];
      break;
    }
  return out;
}

}  // namespace msk
