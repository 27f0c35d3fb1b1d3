#pragma once
// The point of an ellipse or ellipsoid nearest a given point: what OpenSim's ellipsoid wrap
// asks of it many times per wrap (path/opensim_ellipsoid_wrap.cpp).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace msk::internal {

// The point of the ellipse or ellipsoid Σ (x_i/a_i)² = 1 (dimension n = 2 or 3) nearest y:
// x_i = a_i² y_i / (t + a_i²) with t the root of F(t) = Σ (a_i y_i / (t + a_i²))² − 1 above
// −min a_i² (Eberly, "Distance from a point to an ellipse, an ellipsoid…"), by Newton's method
// kept inside a bracket. A zero component along the smallest axis whose root would lie past that
// axis's pole puts the point on the positive side of that axis, as OpenSim's Graphics Gems code does.
template <int n>
inline Eigen::Matrix<double, n, 1> NearestOnEllipsoid(const Eigen::Matrix<double, n, 1>& a, const Eigen::Matrix<double, n, 1>& y, double* t_hint = nullptr) {
  const Eigen::Matrix<double, n, 1> a2 = a.cwiseProduct(a);
  auto F = [&](double t, double& dF) {
    double f = -1;
    dF = 0;
    for (int i = 0; i < n; ++i) {
      const double r = a[i] * y[i] / (t + a2[i]);
      f += r * r;
      dF -= 2 * r * r / (t + a2[i]);
    }
    return f;
  };
  int kmin = 0;
  for (int i = 1; i < n; ++i)
    if (a2[i] < a2[kmin]) kmin = i;
  double lo = -a2[kmin];
  double dF;
  if (y[kmin] == 0) {
    // F has no pole at −a_kmin²: if it is already ≤ 0 there, the nearest point leaves the plane y_kmin = 0.
    if (F(lo, dF) <= 0) {
      Eigen::Matrix<double, n, 1> x;
      double s = 0;
      for (int i = 0; i < n; ++i) {
        x[i] = i == kmin ? 0 : a2[i] * y[i] / (lo + a2[i]);
        if (i != kmin) s += (x[i] / a[i]) * (x[i] / a[i]);
      }
      x[kmin] = a[kmin] * std::sqrt(std::max(0.0, 1 - s));
      return x;
    }
  }
  double hi = F(0, dF) < 0 ? 0 : a.maxCoeff() * y.norm();
  double t = t_hint && *t_hint > lo && *t_hint < hi ? *t_hint : hi;
  for (int it = 0; it < 100; ++it) {
    const double f = F(t, dF);
    if (f > 0) lo = t; else hi = t;
    if (std::abs(f) < 1e-14 || hi - lo <= 1e-15 * std::max(1.0, std::abs(t))) break;
    double next = t - f / dF;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    t = next;
  }
  if (t_hint) *t_hint = t;
  Eigen::Matrix<double, n, 1> x;
  for (int i = 0; i < n; ++i) x[i] = a2[i] * y[i] / (t + a2[i]);
  return x;
}

}  // namespace msk::internal
