#include "base/numeric/natural_cubic_spline.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace base {

NaturalCubicSpline::NaturalCubicSpline(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& y)
    : t_(t), y_(y), M_(Eigen::MatrixXd::Zero(y.rows(), y.cols())) {
  const Eigen::Index n = t.size();
  if (n < 2) throw std::invalid_argument("cubic spline: needs at least 2 samples, got " + std::to_string(n));
  if (y.rows() != n) throw std::invalid_argument("cubic spline: " + std::to_string(y.rows()) + " value rows for " + std::to_string(n) + " times");
  for (Eigen::Index k = 1; k < n; ++k)
    if (!(t[k] > t[k - 1]))
      throw std::invalid_argument("cubic spline: times must increase strictly (sample " + std::to_string(k) + ": " +
                                  std::to_string(t[k - 1]) + " then " + std::to_string(t[k]) + ")");
  if (n == 2) return;  // a straight line: M = 0
  // Thomas algorithm on the interior unknowns M_1..M_{n-2}; M_0 = M_{n-1} = 0 (natural ends).
  const Eigen::Index m = n - 2;
  Eigen::VectorXd diag(m), upper(m);
  Eigen::MatrixXd rhs(m, y.cols());
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index k = i + 1;
    const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
    diag[i] = 2 * (h0 + h1);
    upper[i] = h1;
    rhs.row(i) = 6 * ((y.row(k + 1) - y.row(k)) / h1 - (y.row(k) - y.row(k - 1)) / h0);
    if (i > 0) {  // eliminate the sub-diagonal entry h0 against the previous row
      const double w = h0 / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs.row(i) -= w * rhs.row(i - 1);
    }
  }
  M_.row(m) = rhs.row(m - 1) / diag[m - 1];
  for (Eigen::Index i = m - 2; i >= 0; --i) M_.row(i + 1) = (rhs.row(i) - upper[i] * M_.row(i + 2)) / diag[i];
}

void NaturalCubicSpline::Evaluate(double t, int derivative, Eigen::Ref<Eigen::RowVectorXd> out) const {
  const Eigen::Index n = t_.size();
  const double span = t_[n - 1] - t_[0];
  // Tolerate round-off at the ends (a clock computed as k·dt), never real extrapolation.
  if (t < t_[0] - 1e-9 * span || t > t_[n - 1] + 1e-9 * span)
    throw std::out_of_range("cubic spline: time " + std::to_string(t) + " is outside the samples [" + std::to_string(t_[0]) + ", " +
                            std::to_string(t_[n - 1]) + "]");
  const Eigen::Index k = std::clamp<Eigen::Index>(std::upper_bound(t_.data(), t_.data() + n, t) - t_.data() - 1, 0, n - 2);
  const double h = t_[k + 1] - t_[k];
  const double A = (t_[k + 1] - t) / h, B = 1 - A;
  switch (derivative) {
    case 0:
      out = A * y_.row(k) + B * y_.row(k + 1) + ((A * A * A - A) * M_.row(k) + (B * B * B - B) * M_.row(k + 1)) * (h * h / 6);
      break;
    case 1:  // dA/dt = −1/h, dB/dt = 1/h
      out = (y_.row(k + 1) - y_.row(k)) / h + (-(3 * A * A - 1) * M_.row(k) + (3 * B * B - 1) * M_.row(k + 1)) * (h / 6);
      break;
    case 2:
      out = A * M_.row(k) + B * M_.row(k + 1);
      break;
    default:
      throw std::invalid_argument("cubic spline: derivative must be 0, 1 or 2");
  }
}

Eigen::MatrixXd NaturalCubicSpline::Sample(const Eigen::Ref<const Eigen::VectorXd>& times, int derivative) const {
  Eigen::MatrixXd out(times.size(), y_.cols());
  Eigen::RowVectorXd row(y_.cols());
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    Evaluate(times[i], derivative, row);
    out.row(i) = row;
  }
  return out;
}

}  // namespace base
