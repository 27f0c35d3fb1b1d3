#pragma once
// The point of an ellipse or ellipsoid "nearest" a given point as OpenSim's ellipsoid wrap finds
// it, many times per wrap (path/opensim_ellipsoid_wrap.cpp).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace msk::internal {

// The nearest point as OpenSim 4.6's WrapEllipsoid finds it (Eberly's Graphics Gems IV method):
// Newton's method on the polynomial form of the condition, Π(t + a_i²)² − Σ a_i² y_i² Π_{j≠i}
// (t + a_j²)² = 0, from t = 0 (y inside) or t = max a_i · |y| (outside), stopped as soon as the
// polynomial is under 1e-9 in absolute value (64 steps at most), in the coordinates OpenSim works
// in (scaled so that the semi-axes sum to 3). Usually that is the nearest point; but Newton's
// method can end at another root of the polynomial, which is then no nearest point at all. On
// TRIlonghh (semi-axes 35, 20, 20 mm) at reference pose 0, 23 of the fan's 298 chord points get
// such a point, up to 13 mm from the true one and its fan blade turned by up to 0.94 rad; their sum
// tilts the wrapping plane by 0.7 mrad. Used only under OpenSim's conventions.
// A point within 2e-13 of a coordinate plane (or `plane` ≥ 0: that plane) is solved in the plane's
// ellipse, the one with the smaller semi-axes when several planes qualify.
inline Eigen::Vector2d GemsNearestOnEllipse(double a, double b, double u, double v) {
  constexpr double kRoundoff = 2e-13;  // OpenSim's EQUAL_WITHIN_ERROR
  const double a2 = a * a, b2 = b * b, a2u2 = a2 * u * u, b2v2 = b2 * v * v;
  const bool on_y_axis = std::abs(u) <= kRoundoff, on_x_axis = std::abs(v) <= kRoundoff;
  if (on_y_axis && on_x_axis) return a < b ? Eigen::Vector2d(u < 0 ? -a : a, v) : Eigen::Vector2d(u, v < 0 ? -b : b);
  if (on_y_axis) {
    if (a >= b || std::abs(v) >= b - a2 / b) return Eigen::Vector2d(u, v >= 0 ? b : -b);
    const double y = b2 * v / (b2 - a2), yb = y / b;
    return Eigen::Vector2d(a * std::sqrt(std::abs(1 - yb * yb)), y);
  }
  if (on_x_axis) {
    if (b >= a || std::abs(u) >= a - b2 / a) return Eigen::Vector2d(u >= 0 ? a : -a, v);
    const double x = a2 * u / (a2 - b2), xa = x / a;
    return Eigen::Vector2d(x, b * std::sqrt(std::abs(1 - xa * xa)));
  }
  double t = (u / a) * (u / a) + (v / b) * (v / b) < 1.0 ? 0.0 : std::max(a, b) * std::sqrt(u * u + v * v);
  double P = 0, Q = 0;
  for (int i = 0; i < 64; ++i) {
    P = t + a2;
    Q = t + b2;
    const double f = P * P * Q * Q - a2u2 * Q * Q - b2v2 * P * P;
    if (std::abs(f) < 1e-9) break;
    t -= f / (2.0 * (P * Q * (P + Q) - a2u2 * Q - b2v2 * P));
  }
  return Eigen::Vector2d(a2 * u / P, b2 * v / Q);
}

// The general (off-plane) case of GemsNearestOnEllipsoid as a state one Newton step at a time,
// so that many points can be stepped together on SIMD lanes (the fan,
// path/internal/ellipsoid_nearest_lanes.hpp) with each one's arithmetic and stop exactly as alone.
struct GemsSextic {
  Eigen::Vector3d a2;  // squared semi-axes
  double A = 0, B = 0, C = 0, t = 0;
  double P = 0, Q = 0, R = 0;  // t + a_i² at the last step taken
  GemsSextic() = default;  // a slot to assign a state to (the fan's array)
  GemsSextic(const Eigen::Vector3d& a, const Eigen::Vector3d& y) : a2(a.cwiseProduct(a)) {
    A = a2[0] * y[0] * y[0];
    B = a2[1] * y[1] * y[1];
    C = a2[2] * y[2] * y[2];
    const double inside = (y[0] / a[0]) * (y[0] / a[0]) + (y[1] / a[1]) * (y[1] / a[1]) + (y[2] / a[2]) * (y[2] / a[2]);
    t = inside < 1.0 ? 0.0 : a.maxCoeff() * std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  }
  // One step; true once the polynomial is under 1e-9 at t (t then stays).
  bool Step() {
    P = t + a2[0];
    Q = t + a2[1];
    R = t + a2[2];
    // The polynomial and its derivative from the pairwise products (the same values as
    // OpenSim's term-by-term form to rounding, in 18 multiplications instead of 25).
    const double PQ = P * Q, PR = P * R, QR = Q * R, PQR = PQ * R;
    const double f = PQR * PQR - A * (QR * QR) - B * (PR * PR) - C * (PQ * PQ);
    if (std::abs(f) < 1e-09) return true;
    t -= f / (2.0 * (PQR * (QR + PR + PQ) - A * QR * (Q + R) - B * PR * (P + R) - C * PQ * (P + Q)));
    return false;
  }
  // Steps until the stop, 64 steps at most (OpenSim's limit).
  void Solve() {
    for (int it = 0; it < 64 && !Step(); ++it) {
    }
  }
  // The point at the last step (after 64 steps without the stop OpenSim leaves its output unset;
  // the last step's point is kept here).
  Eigen::Vector3d Point(const Eigen::Vector3d& y) const { return Eigen::Vector3d(a2[0] * y[0] / P, a2[1] * y[1] / Q, a2[2] * y[2] / R); }
};

// True when y lies within OpenSim's 2e-13 of a coordinate plane (its planar special case).
inline bool GemsOnCoordinatePlane(const Eigen::Vector3d& y) {
  return std::abs(y[0]) <= 2e-13 || std::abs(y[1]) <= 2e-13 || std::abs(y[2]) <= 2e-13;
}

inline Eigen::Vector3d GemsNearestOnEllipsoid(const Eigen::Vector3d& a, const Eigen::Vector3d& y, int plane = -1) {
  constexpr double kRoundoff = 2e-13;
  if (plane < 0) {
    double smallest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (!(std::abs(y[i]) <= kRoundoff)) continue;
      double sum = 0;
      for (int j = 0; j < 3; ++j)
        if (j != i) sum += a[j];
      if (smallest > sum) {
        plane = i;
        smallest = sum;
      }
    }
  }
  if (plane >= 0) {
    // The ellipse in the plane y_plane = 0, its axes in OpenSim's order (yz, zx, xy).
    const int i = (plane + 1) % 3, j = (plane + 2) % 3;
    const Eigen::Vector2d x = GemsNearestOnEllipse(a[i], a[j], y[i], y[j]);
    Eigen::Vector3d out = y;
    out[i] = x[0];
    out[j] = x[1];
    return out;
  }
  GemsSextic sextic(a, y);
  sextic.Solve();
  return sextic.Point(y);
}

}  // namespace msk::internal
