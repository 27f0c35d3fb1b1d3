#include "base/signal/linear_filter.hpp"

#include <Eigen/LU>
#include <stdexcept>
#include <string>

namespace base {
namespace {

// b and a padded to a common length n and normalised by a[0].
struct Normalised {
  Eigen::VectorXd b, a;
};

Normalised Normalise(const TransferFunction& tf) {
  if (tf.a.size() == 0 || tf.b.size() == 0 || tf.a[0] == 0) throw std::invalid_argument("filter: a[0] must be non-zero");
  const Eigen::Index n = std::max(tf.a.size(), tf.b.size());
  Normalised out{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  out.b.head(tf.b.size()) = tf.b / tf.a[0];
  out.a.head(tf.a.size()) = tf.a / tf.a[0];
  return out;
}

}  // namespace

Eigen::VectorXd Lfilter(const TransferFunction& tf, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& state) {
  const Normalised f = Normalise(tf);
  const Eigen::Index m = f.a.size() - 1;
  Eigen::VectorXd s = Eigen::VectorXd::Zero(m);
  if (state.size() != 0) {
    if (state.size() != m) throw std::invalid_argument("filter: state needs " + std::to_string(m) + " entries");
    s = state;
  }
  Eigen::VectorXd y(x.size());
  for (Eigen::Index n = 0; n < x.size(); ++n) {
    // Summation order as in SciPy's lfilter, so that results agree to the last bits on this
    // poorly conditioned (poles near z = 1) low-pass.
    const double yn = (m > 0 ? s[0] : 0.0) + f.b[0] * x[n];
    for (Eigen::Index i = 0; i + 1 < m; ++i) s[i] = s[i + 1] + x[n] * f.b[i + 1] - yn * f.a[i + 1];
    if (m > 0) s[m - 1] = x[n] * f.b[m] - yn * f.a[m];
    y[n] = yn;
  }
  return y;
}

Eigen::VectorXd LfilterSteadyState(const TransferFunction& tf) {
  const Normalised f = Normalise(tf);
  const Eigen::Index m = f.a.size() - 1;
  if (m == 0) return Eigen::VectorXd();
  // Companion matrix of a: first row −a[1:], ones on the sub-diagonal.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
  A.row(0) = -f.a.tail(m).transpose();
  for (Eigen::Index i = 1; i < m; ++i) A(i, i - 1) = 1;
  const Eigen::MatrixXd I_minus_At = Eigen::MatrixXd::Identity(m, m) - A.transpose();
  const Eigen::VectorXd rhs = f.b.tail(m) - f.a.tail(m) * f.b[0];
  return I_minus_At.partialPivLu().solve(rhs);
}

Eigen::VectorXd FiltFilt(const TransferFunction& tf, const Eigen::Ref<const Eigen::VectorXd>& x, int pad) {
  const Eigen::Index len = std::max(tf.a.size(), tf.b.size());
  const Eigen::Index p = pad < 0 ? 3 * len : pad;
  const Eigen::Index n = x.size();
  if (n <= p)
    throw std::invalid_argument("filtfilt: the signal has " + std::to_string(n) + " samples; zero-phase filtering needs more than " +
                                std::to_string(p) + " (the padding)");
  Eigen::VectorXd ext(n + 2 * p);
  for (Eigen::Index k = 0; k < p; ++k) {
    ext[k] = 2 * x[0] - x[p - k];              // left: 2x₀ − x_p … 2x₀ − x₁
    ext[n + p + k] = 2 * x[n - 1] - x[n - 2 - k];  // right: 2x_{N−1} − x_{N−2} …
  }
  ext.segment(p, n) = x;
  const Eigen::VectorXd zi = LfilterSteadyState(tf);
  const Eigen::VectorXd forward = Lfilter(tf, ext, zi * ext[0]);
  const Eigen::VectorXd reversed = forward.reverse();
  const Eigen::VectorXd backward = Lfilter(tf, reversed, zi * reversed[0]);
  return backward.reverse().segment(p, n);
}

}  // namespace base
