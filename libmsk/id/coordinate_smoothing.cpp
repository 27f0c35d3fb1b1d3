#include "msk/id/coordinate_smoothing.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "msk/model/coupler_jacobian.hpp"
#include "msk/model/kinematics.hpp"

namespace msk {

void QuinticSplineDerivatives(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& y, Eigen::MatrixXd& dy,
                              Eigen::MatrixXd& d2y) {
  const Eigen::Index n = t.size();
  if (n < 3) throw std::invalid_argument("quintic spline: needs at least 3 samples, got " + std::to_string(n));
  if (y.rows() != n) throw std::invalid_argument("quintic spline: values and times differ in length");
  for (Eigen::Index k = 1; k < n; ++k)
    if (!(t[k] > t[k - 1])) throw std::invalid_argument("quintic spline: times must increase (sample " + std::to_string(k) + ")");
  // On interval k with h = t_{k+1} − t_k and s = (t − t_k)/h, the quintic Hermite coefficients
  // are c0 = y0, c1 = h v0, c2 = h² a0/2 and
  //   c3 = 10Δ − 6h v0 − 4h v1 − 1.5h² a0 + 0.5h² a1,
  //   c4 = −15Δ + 8h v0 + 7h v1 + 1.5h² a0 − h² a1,
  //   c5 = 6Δ − 3h v0 − 3h v1 − 0.5h² a0 + 0.5h² a1,          Δ = y1 − y0.
  // Its 3rd/4th derivatives in t: at s = 0, 6c3/h³ and 24c4/h⁴; at s = 1, (6c3 + 24c4 + 60c5)/h³
  // and (24c4 + 120c5)/h⁴. Unknown vector: (v_0, a_0, v_1, a_1, …).
  struct Row {
    double cv0, ca0, cv1, ca1, cdelta;  // coefficient of v0, a0, v1, a1 and of Δ (moved to the right)
  };
  auto third_left = [](double h) {  // 6c3/h³
    return Row{-36 / (h * h), -9 / h, -24 / (h * h), 3 / h, 60 / (h * h * h)};
  };
  auto fourth_left = [](double h) {  // 24c4/h⁴
    return Row{192 / (h * h * h), 36 / (h * h), 168 / (h * h * h), -24 / (h * h), -360 / (h * h * h * h)};
  };
  auto third_right = [](double h) {  // (6c3 + 24c4 + 60c5)/h³ = (60Δ − 24h v0 − 36h v1 − 3h² a0 + 9h² a1)/h³
    return Row{-24 / (h * h), -3 / h, -36 / (h * h), 9 / h, 60 / (h * h * h)};
  };
  auto fourth_right = [](double h) {  // (24c4 + 120c5)/h⁴ = (360Δ − 168h v0 − 192h v1 − 24h² a0 + 36h² a1)/h⁴
    return Row{-168 / (h * h * h), -24 / (h * h), -192 / (h * h * h), 36 / (h * h), 360 / (h * h * h * h)};
  };
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<std::pair<int, std::vector<std::pair<Row, int>>>> eqs;  // rhs: Σ −cdelta Δ_k
  Eigen::Index row = 0;
  std::vector<std::vector<std::pair<int, double>>> rhs_terms;  // per equation: (interval, −coefficient of Δ)
  auto add = [&](const Row& r, Eigen::Index k, double sign, std::vector<std::pair<int, double>>& rhs) {
    trip.emplace_back(row, 2 * k, sign * r.cv0);
    trip.emplace_back(row, 2 * k + 1, sign * r.ca0);
    trip.emplace_back(row, 2 * k + 2, sign * r.cv1);
    trip.emplace_back(row, 2 * k + 3, sign * r.ca1);
    rhs.emplace_back(static_cast<int>(k), -sign * r.cdelta);
  };
  const auto h = [&](Eigen::Index k) { return t[k + 1] - t[k]; };
  // Natural end at t_0: 3rd and 4th derivatives zero on the first interval's left end.
  for (int e = 0; e < 2; ++e) {
    std::vector<std::pair<int, double>> rhs;
    add(e == 0 ? third_left(h(0)) : fourth_left(h(0)), 0, 1.0, rhs);
    rhs_terms.push_back(rhs);
    ++row;
  }
  // Interior knots: the right end of interval k−1 meets the left end of interval k.
  for (Eigen::Index k = 1; k + 1 < n; ++k)
    for (int e = 0; e < 2; ++e) {
      std::vector<std::pair<int, double>> rhs;
      add(e == 0 ? third_right(h(k - 1)) : fourth_right(h(k - 1)), k - 1, 1.0, rhs);
      add(e == 0 ? third_left(h(k)) : fourth_left(h(k)), k, -1.0, rhs);
      rhs_terms.push_back(rhs);
      ++row;
    }
  for (int e = 0; e < 2; ++e) {
    std::vector<std::pair<int, double>> rhs;
    add(e == 0 ? third_right(h(n - 2)) : fourth_right(h(n - 2)), n - 2, 1.0, rhs);
    rhs_terms.push_back(rhs);
    ++row;
  }
  Eigen::SparseMatrix<double> A(2 * n, 2 * n);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw std::runtime_error("quintic spline: the system is singular");
  dy.resize(n, y.cols());
  d2y.resize(n, y.cols());
  Eigen::VectorXd b(2 * n);
  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    for (Eigen::Index r = 0; r < 2 * n; ++r) {
      double s = 0;
      for (const auto& [k, coef] : rhs_terms[static_cast<size_t>(r)]) s += coef * (y(k + 1, c) - y(k, c));
      b[r] = s;
    }
    const Eigen::VectorXd x = lu.solve(b);
    for (Eigen::Index k = 0; k < n; ++k) {
      dy(k, c) = x[2 * k];
      d2y(k, c) = x[2 * k + 1];
    }
  }
}

Eigen::VectorXd OpenSimLowpassIir(const Eigen::Ref<const Eigen::VectorXd>& x, double T, double fc) {
  const Eigen::Index N = x.size();
  if (!(T > 0)) throw std::invalid_argument("low-pass: sample interval must be positive");
  if (N < 4) throw std::invalid_argument("low-pass: needs at least 4 samples");
  if (fc >= 0.5 / T) fc = 0.49 / T;
  const double wa = std::tan(2 * M_PI * fc * T / 2.0), wa2 = wa * wa, wa3 = wa2 * wa;
  const double denom = (wa + 1) * (wa * wa + wa + 1.0);
  const double a[4] = {wa3 / denom, 3 * wa3 / denom, 3 * wa3 / denom, wa3 / denom};
  const double b[4] = {1, (3 * wa3 + 2 * wa2 - 2 * wa - 3) / denom, (3 * wa3 - 2 * wa2 - 2 * wa + 3) / denom, (wa - 1) * (wa2 - wa + 1) / denom};
  auto pass = [&](const Eigen::VectorXd& s) {
    Eigen::VectorXd f(N);
    for (Eigen::Index i = 0; i <= 3; ++i) f[i] = s[i];
    for (Eigen::Index i = 3; i < N; ++i)
      f[i] = a[0] * s[i] + a[1] * s[i - 1] + a[2] * s[i - 2] + a[3] * s[i - 3] - b[1] * f[i - 1] - b[2] * f[i - 2] - b[3] * f[i - 3];
    return f;
  };
  const Eigen::VectorXd forward = pass(x);
  const Eigen::VectorXd backward = pass(forward.reverse());
  return backward.reverse();
}

Eigen::VectorXd OddPad(const Eigen::Ref<const Eigen::VectorXd>& x, int pad) {
  const Eigen::Index n = x.size();
  if (pad < 0 || pad >= n) throw std::invalid_argument("pad: size must lie in [0, " + std::to_string(n - 1) + "]");
  Eigen::VectorXd s(n + 2 * pad);
  for (int i = 0; i < pad; ++i) {
    s[i] = 2 * x[0] - x[pad - i];
    s[pad + n + i] = 2 * x[n - 1] - x[n - 2 - i];
  }
  s.segment(pad, n) = x;
  return s;
}

// The quintic Hermite piece of the interval holding x, from the knot values, slopes and
// curvatures (the coefficients of QuinticSplineDerivatives' comment).
Eigen::MatrixXd QuinticSplineValues(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, const std::vector<double>& x) {
  Eigen::MatrixXd v, a;
  QuinticSplineDerivatives(t, y, v, a);
  const Eigen::Index n = t.size();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(x.size()), y.cols());
  Eigen::Index k = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    while (k + 2 < n && x[i] >= t[k + 1]) ++k;
    const double h = t[k + 1] - t[k], s = (x[i] - t[k]) / h;
    for (Eigen::Index c = 0; c < y.cols(); ++c) {
      const double d = y(k + 1, c) - y(k, c), v0 = h * v(k, c), v1 = h * v(k + 1, c), a0 = h * h * a(k, c), a1 = h * h * a(k + 1, c);
      const double c3 = 10 * d - 6 * v0 - 4 * v1 - 1.5 * a0 + 0.5 * a1;
      const double c4 = -15 * d + 8 * v0 + 7 * v1 + 1.5 * a0 - a1;
      const double c5 = 6 * d - 3 * v0 - 3 * v1 - 0.5 * a0 + 0.5 * a1;
      out(static_cast<Eigen::Index>(i), c) = y(k, c) + s * (v0 + s * (0.5 * a0 + s * (c3 + s * (c4 + s * c5))));
    }
  }
  return out;
}

SmoothedCoordinates SmoothCoordinates(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& q, double cutoff,
                                      AccelerationSource source) {
  const Eigen::Index n = t.size();
  SmoothedCoordinates out;
  Eigen::MatrixXd unused;
  if (cutoff <= 0) {
    out.t = t;
    out.q = q;
    QuinticSplineDerivatives(t, q, out.u, out.udot);
    if (source == AccelerationSource::kSpeedSpline) QuinticSplineDerivatives(t, out.u, out.udot, unused);
    return out;
  }
  if (n < 4) throw std::invalid_argument("low-pass: needs at least 4 samples");
  // OpenSim's Storage::pad(size/2) and lowpassIIR: both ends padded by odd reflection (times
  // too), then the IIR at the padded series' smallest step.
  const int pad = static_cast<int>(n / 2);
  const double dt_mean = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  bool uniform = true;
  for (Eigen::Index k = 1; k < n; ++k) uniform = uniform && std::abs(t[k] - t[k - 1] - dt_mean) <= 1e-6 * dt_mean;
  Eigen::VectorXd tp;
  Eigen::MatrixXd padded(n + 2 * pad, q.cols());
  for (Eigen::Index c = 0; c < q.cols(); ++c) padded.col(c) = OddPad(q.col(c), pad);
  double dt = dt_mean;
  if (uniform) {
    // Uniform to rounding: the exact grid (OpenSim's own step test would resample it at the
    // smallest rounded step, a change below the file's precision).
    tp.resize(n + 2 * pad);
    for (Eigen::Index k = 0; k < tp.size(); ++k) tp[k] = t[0] + static_cast<double>(k - pad) * dt;
  } else {
    // Times not uniform (e.g. 60 Hz printed with 3 decimals: steps of 0.016 and 0.017 s).
    // OpenSim resamples the padded series at its smallest step with the interpolating quintic
    // spline (GCVSplineSet of degree 5, no smoothing), at x = x_min, x_min + dt, … accumulated
    // while x <= x_max (GCVSplineSet::constructStorage), and filters that.
    const Eigen::VectorXd tpad = OddPad(t, pad);
    dt = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 1; k < tpad.size(); ++k) dt = std::min(dt, tpad[k] - tpad[k - 1]);
    if (!(dt > 0)) throw std::invalid_argument("low-pass filtering needs increasing times");
    std::vector<double> x;
    for (double xi = tpad[0]; xi <= tpad[tpad.size() - 1]; xi += dt) x.push_back(xi);
    padded = QuinticSplineValues(tpad, padded, x);
    tp = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  }
  Eigen::MatrixXd filtered(tp.size(), q.cols());
  for (Eigen::Index c = 0; c < q.cols(); ++c) filtered.col(c) = OpenSimLowpassIir(padded.col(c), dt, cutoff);
  Eigen::MatrixXd du, ddu;
  QuinticSplineDerivatives(tp, filtered, du, ddu);
  if (source == AccelerationSource::kSpeedSpline) {
    const Eigen::MatrixXd speeds = du;
    QuinticSplineDerivatives(tp, speeds, ddu, unused);
  }
  // The frames of the input's span as OpenSim's tools pick them (Storage::findFrameRange): from
  // the last sample at or before the first time to the last at or before the last time.
  Eigen::Index first = pad, count = n;
  if (!uniform) {
    first = 0;
    while (first + 1 < tp.size() && tp[first + 1] <= t[0]) ++first;
    Eigen::Index last = first;
    while (last + 1 < tp.size() && tp[last + 1] <= t[n - 1]) ++last;
    count = last - first + 1;
  }
  out.t = tp.segment(first, count);
  out.q = filtered.middleRows(first, count);
  out.u = du.middleRows(first, count);
  out.udot = ddu.middleRows(first, count);
  return out;
}

SmoothedCoordinates SmoothCoupledCoordinates(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& q,
                                             const std::vector<double>& cutoffs, AccelerationSource source) {
  const std::vector<int> ind = model.IndependentCoordinates();
  const Eigen::Index ni = static_cast<Eigen::Index>(ind.size()), n = t.size(), nq = model.num_coordinates();
  if (cutoffs.size() != ind.size())
    throw std::invalid_argument("coupled smoothing: " + std::to_string(ind.size()) + " independent coordinates but " + std::to_string(cutoffs.size()) +
                                " cutoffs");
  if (q.cols() != nq || q.rows() != n) throw std::invalid_argument("coupled smoothing: q must be samples x " + std::to_string(nq));
  Eigen::MatrixXd qi(n, ni), ui(n, ni), ai(n, ni);
  for (Eigen::Index k = 0; k < ni; ++k) {
    const SmoothedCoordinates one = SmoothCoordinates(t, q.col(ind[static_cast<size_t>(k)]), cutoffs[static_cast<size_t>(k)], source);
    if (one.t.size() != n) throw std::invalid_argument("coupled smoothing: the times must be uniformly sampled (this input would be resampled)");
    qi.col(k) = one.q.col(0);
    ui.col(k) = one.u.col(0);
    ai.col(k) = one.udot.col(0);
  }
  SmoothedCoordinates out;
  out.t = t;
  out.q.resize(n, nq);
  out.u.resize(n, nq);
  out.udot.resize(n, nq);
  Eigen::MatrixXd J(nq, ni), Jp(nq, ni), Jm(nq, ni);
  Eigen::VectorXd qf(nq), qp(nq), qm(nq);
  constexpr double kEps = 1e-6;  // s: the central difference of J along the motion
  for (Eigen::Index f = 0; f < n; ++f) {
    qf = q.row(0).transpose();  // locked coordinates keep their value
    for (Eigen::Index k = 0; k < ni; ++k) qf[ind[static_cast<size_t>(k)]] = qi(f, k);
    ApplyCouplers(model, qf);
    qp = qf, qm = qf;
    for (Eigen::Index k = 0; k < ni; ++k) {
      qp[ind[static_cast<size_t>(k)]] += kEps * ui(f, k);
      qm[ind[static_cast<size_t>(k)]] -= kEps * ui(f, k);
    }
    ApplyCouplers(model, qp);
    ApplyCouplers(model, qm);
    CalcCouplerJacobian(model, qf, ind, J);
    CalcCouplerJacobian(model, qp, ind, Jp);
    CalcCouplerJacobian(model, qm, ind, Jm);
    const Eigen::VectorXd u = ui.row(f).transpose();
    out.q.row(f) = qf.transpose();
    out.u.row(f) = (J * u).transpose();
    out.udot.row(f) = (J * ai.row(f).transpose() + (Jp - Jm) / (2 * kEps) * u).transpose();
  }
  return out;
}

}  // namespace msk
