#include "base/signal/fft.hpp"

#include <cmath>
#include <vector>

namespace base {
namespace {

using Complex = std::complex<double>;

int SmallestFactor(int n) {
  for (int f : {4, 2, 3, 5}) if (n % f == 0) return f;
  for (int f = 7; f * f <= n; f += 2) if (n % f == 0) return f;
  return n;
}

// W_N^j = exp(−2πi j/N) for j < N, each computed directly (no recurrence, so the error stays
// at round-off); a sub-transform of length n uses W_n^q = W_N^{(q mod n)·N/n}. One sine and
// cosine per point instead of one per term of every sum.
struct Twiddles {
  std::vector<Complex> w;
  long long N = 1;
  Complex operator()(long long q, long long n) const { return w[static_cast<size_t>((q % n) * (N / n))]; }
};

// out[k] for k < n from in[j·stride], recursively.
void Transform(const Complex* in, int n, int stride, Complex* out, const Twiddles& W) {
  if (n == 1) {
    out[0] = in[0];
    return;
  }
  const int p = SmallestFactor(n);
  if (p == n) {  // prime: direct sum
    for (int k = 0; k < n; ++k) {
      Complex s = 0;
      for (int j = 0; j < n; ++j) s += in[static_cast<long long>(j) * stride] * W(static_cast<long long>(j) * k, n);
      out[k] = s;
    }
    return;
  }
  const int m = n / p;
  // Sub-transforms of the p decimated sequences, stored one after another.
  std::vector<Complex> sub(static_cast<size_t>(n));
  for (int r = 0; r < p; ++r) Transform(in + static_cast<long long>(r) * stride, m, stride * p, sub.data() + static_cast<size_t>(r) * m, W);
  for (int k = 0; k < n; ++k) {
    Complex s = 0;
    for (int r = 0; r < p; ++r) s += W(static_cast<long long>(r) * k, n) * sub[static_cast<size_t>(r) * m + k % m];
    out[k] = s;
  }
}

}  // namespace

ComplexVector Dft(const Eigen::Ref<const ComplexVector>& x) {
  const ComplexVector in = x;  // contiguous
  ComplexVector out(in.size());
  if (in.size() > 0) {
    Twiddles W;
    W.N = in.size();
    W.w.resize(static_cast<size_t>(W.N));
    for (long long j = 0; j < W.N; ++j) W.w[static_cast<size_t>(j)] = std::polar(1.0, -2.0 * M_PI * static_cast<double>(j) / static_cast<double>(W.N));
    Transform(in.data(), static_cast<int>(in.size()), 1, out.data(), W);
  }
  return out;
}

ComplexVector RealDft(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const ComplexVector full = Dft(x.cast<Complex>());
  return full.head(x.size() / 2 + 1);
}

Eigen::VectorXd RealDftFrequencies(int n, double fs) {
  Eigen::VectorXd f(n / 2 + 1);
  const double span = n * (1.0 / fs);  // NumPy rfftfreq: k / (n d), d = 1/fs
  for (int k = 0; k <= n / 2; ++k) f[k] = k / span;
  return f;
}

}  // namespace base
