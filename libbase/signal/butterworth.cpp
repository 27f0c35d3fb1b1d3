#include "base/signal/butterworth.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

namespace base {
namespace {

using Complex = std::complex<double>;
using Roots = std::vector<Complex>;

// Coefficients of Π (z − r_k), highest power first; real when the roots come in conjugate pairs.
// Each factor multiplies in as c'_i = c_i + c_{i−1}·(−r), with the real and imaginary parts of
// the two products summed separately before they are combined — NumPy's convolution does it
// this way, and a narrow low-pass's coefficients are sensitive enough (see Divide) that the
// last bit matters.
Eigen::VectorXd PolynomialFromRoots(const Roots& roots) {
  std::vector<Complex> c{1.0};
  for (const Complex& r : roots) {
    const double br = -r.real(), bi = -r.imag();
    std::vector<Complex> next(c.size() + 1);
    for (size_t i = 0; i < next.size(); ++i) {
      double rr = 0, ii = 0, ri = 0, ir = 0;  // Σ x_r y_r, Σ x_i y_i, Σ x_r y_i, Σ x_i y_r
      if (i >= 1) {
        const Complex& x = c[i - 1];
        rr += x.real() * br;
        ii += x.imag() * bi;
        ri += x.real() * bi;
        ir += x.imag() * br;
      }
      if (i < c.size()) {  // times 1 + 0i
        rr += c[i].real();
        ir += c[i].imag();
      }
      next[i] = Complex(rr - ii, ri + ir);
    }
    c = std::move(next);
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(c.size()));
  for (size_t i = 0; i < c.size(); ++i) out[static_cast<Eigen::Index>(i)] = c[i].real();
  return out;
}

// Complex division by Smith's algorithm (Smith 1962, CACM 5(8) 435), the one NumPy uses. The
// transfer-function coefficients of a narrow low-pass are so sensitive (poles near z = 1) that
// one-ulp differences in the poles move a filtered signal by ~1e-9 of its range; dividing as
// SciPy does keeps our coefficients on SciPy's.
Complex Divide(const Complex& a, const Complex& b) {
  const double ar = a.real(), ai = a.imag(), br = b.real(), bi = b.imag();
  if (std::abs(br) >= std::abs(bi)) {
    const double rat = bi / br, scl = 1.0 / (br + bi * rat);
    return {(ar + ai * rat) * scl, (ai - ar * rat) * scl};
  }
  const double rat = br / bi, scl = 1.0 / (bi + br * rat);
  return {(ar * rat + ai) * scl, (ai * rat - ar) * scl};
}

Complex Product(const Roots& r, double shift) {  // Π (shift − r_k)
  Complex p = 1.0;
  for (const Complex& x : r) p *= shift - x;
  return p;
}

void RequireEdge(double f, double fs, const char* which) {
  if (!(f > 0) || !(f < fs / 2))
    throw std::invalid_argument(std::string("Butterworth: ") + which + " " + std::to_string(f) + " Hz must lie strictly between 0 and the Nyquist frequency " +
                                std::to_string(fs / 2) + " Hz; the sampling rate is too low for the filter");
}

}  // namespace

FilterBand ParseFilterBand(const std::string& b) {
  if (b == "low" || b == "lowpass") return FilterBand::kLowPass;
  if (b == "high" || b == "highpass") return FilterBand::kHighPass;
  if (b == "bandpass") return FilterBand::kBandPass;
  if (b == "bandstop") return FilterBand::kBandStop;
  throw std::invalid_argument("band must be low, high, bandpass or bandstop, not '" + b + "'");
}

TransferFunction DesignButterworth(int order, FilterBand band, double fs, double lo, double hi) {
  if (order < 1) throw std::invalid_argument("Butterworth: order must be at least 1, got " + std::to_string(order));
  if (!(fs > 0)) throw std::invalid_argument("Butterworth: sampling rate must be positive");
  const bool two_edges = band == FilterBand::kBandPass || band == FilterBand::kBandStop;
  RequireEdge(lo, fs, two_edges ? "lower band edge" : "cutoff");
  if (two_edges) {
    RequireEdge(hi, fs, "upper band edge");
    if (!(hi > lo)) throw std::invalid_argument("Butterworth: the upper band edge must be above the lower one");
  }
  // Analogue prototype: poles on the unit circle's left half, no zeros, unit gain.
  Roots z, p;
  for (int k = -order + 1; k < order; k += 2) p.push_back(-std::exp(Complex(0, M_PI * k / (2.0 * order))));
  double gain = 1;
  // Pre-warp the edges for the bilinear transform with f_s' = 2 (edges as fractions of Nyquist).
  const double fs2 = 2.0;
  auto warp = [&](double f) { return 2 * fs2 * std::tan(M_PI * (f / (fs / 2)) / fs2); };
  const int degree = static_cast<int>(p.size() - z.size());
  switch (band) {
    case FilterBand::kLowPass: {
      const double w = warp(lo);
      for (auto& x : p) x *= w;
      gain *= std::pow(w, degree);
      break;
    }
    case FilterBand::kHighPass: {
      const double w = warp(lo);
      gain *= Divide(Product(z, 0), Product(p, 0)).real();  // Π(−z)/Π(−p)
      for (auto& x : p) x = Divide(w, x);
      for (int i = 0; i < degree; ++i) z.push_back(0.0);
      break;
    }
    case FilterBand::kBandPass:
    case FilterBand::kBandStop: {
      const double w1 = warp(lo), w2 = warp(hi), w0 = std::sqrt(w1 * w2), bw = w2 - w1;
      Roots zb, pb;
      auto split = [&](const Roots& in, Roots& out, bool stop) {
        Roots plus, minus;
        for (const Complex& x : in) {
          const Complex s = stop ? Divide(bw / 2, x) : x * (bw / 2);
          const Complex d = std::sqrt(s * s - w0 * w0);
          plus.push_back(s + d);
          minus.push_back(s - d);
        }
        out = plus;
        out.insert(out.end(), minus.begin(), minus.end());
      };
      const bool stop = band == FilterBand::kBandStop;
      if (stop) gain *= Divide(Product(z, 0), Product(p, 0)).real();
      split(z, zb, stop);
      split(p, pb, stop);
      if (stop) {
        for (int i = 0; i < degree; ++i) {
          zb.push_back(Complex(0, w0));
          zb.push_back(Complex(0, -w0));
        }
      } else {
        for (int i = 0; i < degree; ++i) zb.push_back(0.0);
        gain *= std::pow(bw, degree);
      }
      z = zb;
      p = pb;
      break;
    }
  }
  // Bilinear transform z = (2f_s' + s)/(2f_s' − s); zeros at infinity go to z = −1.
  const double c = 2 * fs2;
  gain *= Divide(Product(z, c), Product(p, c)).real();
  Roots zd, pd;
  for (const Complex& x : z) zd.push_back(Divide(c + x, c - x));
  for (const Complex& x : p) pd.push_back(Divide(c + x, c - x));
  for (size_t i = z.size(); i < p.size(); ++i) zd.push_back(-1.0);
  TransferFunction tf;
  tf.b = gain * PolynomialFromRoots(zd);
  tf.a = PolynomialFromRoots(pd);
  return tf;
}

}  // namespace base
