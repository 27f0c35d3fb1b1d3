#include "base/signal/spectrum.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "base/signal/fft.hpp"

namespace base {

PowerSpectrum WelchPsd(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const WelchSettings& s) {
  const int L = s.segment_length, step = s.segment_length - s.overlap;
  if (L < 2 || s.overlap < 0 || step < 1) throw std::invalid_argument("Welch: need segment length ≥ 2 and 0 ≤ overlap < segment length");
  if (x.size() < L)
    throw std::invalid_argument("Welch: " + std::to_string(x.size()) + " samples is shorter than one segment of " + std::to_string(L));
  Eigen::VectorXd w(L);
  for (int n = 0; n < L; ++n) w[n] = 0.5 - 0.5 * std::cos(2 * M_PI * n / L);  // periodic Hann
  const double scale = 1.0 / (fs * w.squaredNorm());
  PowerSpectrum out;
  out.segments = static_cast<int>((x.size() - L) / step + 1);
  out.frequency = RealDftFrequencies(L, fs);
  out.density = Eigen::VectorXd::Zero(L / 2 + 1);
  for (int k = 0; k < out.segments; ++k) {
    const Eigen::VectorXd seg = x.segment(static_cast<Eigen::Index>(k) * step, L);
    const Eigen::VectorXd tapered = ((seg.array() - seg.mean()) * w.array()).matrix();
    out.density += RealDft(tapered).cwiseAbs2();
  }
  out.density *= scale / out.segments;
  const Eigen::Index last = L % 2 == 0 ? out.density.size() - 1 : out.density.size();
  out.density.segment(1, last - 1) *= 2;  // one-sided: fold the negative frequencies
  return out;
}

Eigen::VectorXd GaussianSmooth(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma, double truncate) {
  if (!(sigma > 0)) throw std::invalid_argument("Gaussian smoothing: sigma must be positive");
  const int radius = static_cast<int>(truncate * sigma + 0.5);
  Eigen::VectorXd w(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k) w[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  w /= w.sum();
  const long n = static_cast<long>(x.size());
  // Half-sample symmetric reflection, repeated for kernels longer than the signal.
  auto at = [&](long i) {
    const long period = 2 * n;
    long j = ((i % period) + period) % period;
    return x[j < n ? j : period - 1 - j];
  };
  Eigen::VectorXd y(n);
  for (long i = 0; i < n; ++i) {
    double s = 0;
    for (int k = -radius; k <= radius; ++k) s += w[k + radius] * at(i + k);
    y[i] = s;
  }
  return y;
}

Eigen::VectorXd WindowedGaussianSmooth(const Eigen::Ref<const Eigen::VectorXd>& x, int window) {
  if (window < 1) throw std::invalid_argument("Gaussian smoothing: window must be at least 1");
  const double sigma = window / 5.0;
  const int lo = -(window / 2), hi = (window + 1) / 2 - 1;
  const long n = static_cast<long>(x.size());
  Eigen::VectorXd y(n);
  for (long i = 0; i < n; ++i) {
    double s = 0, ws = 0;
    for (int k = lo; k <= hi; ++k) {
      if (i + k < 0 || i + k >= n) continue;
      const double wk = std::exp(-0.5 * k * k / (sigma * sigma));
      s += wk * x[i + k];
      ws += wk;
    }
    y[i] = s / ws;
  }
  return y;
}

double MeanFrequency(const Eigen::Ref<const Eigen::VectorXd>& f, const Eigen::Ref<const Eigen::VectorXd>& S) {
  if (f.size() != S.size() || S.size() == 0) throw std::invalid_argument("mean frequency: frequencies and spectrum differ in size");
  return f.dot(S) / S.sum();
}

double PeakFrequency(const Eigen::Ref<const Eigen::VectorXd>& f, const Eigen::Ref<const Eigen::VectorXd>& S) {
  if (f.size() != S.size() || S.size() == 0) throw std::invalid_argument("peak frequency: frequencies and spectrum differ in size");
  Eigen::Index k = 0;
  for (Eigen::Index i = 1; i < S.size(); ++i)
    if (S[i] > S[k]) k = i;
  return f[k];
}

Split SplitEvenly(int n, int parts) {
  if (parts < 1) throw std::invalid_argument("split: parts must be at least 1");
  Split s;
  s.start.resize(parts);
  s.length.resize(parts);
  int at = 0;
  for (int p = 0; p < parts; ++p) {
    s.length[p] = n / parts + (p < n % parts ? 1 : 0);
    s.start[p] = at;
    at += s.length[p];
  }
  return s;
}

}  // namespace base
