#include "msk/muscle/smooth_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace msk {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// Bernstein form of a quintic Bézier and its first two derivatives in u.
double Bezier(const Vec6& p, double u) {
  const double t = 1 - u;
  return p[0] * t * t * t * t * t + 5 * p[1] * u * t * t * t * t + 10 * p[2] * u * u * t * t * t + 10 * p[3] * u * u * u * t * t +
         5 * p[4] * u * u * u * u * t + p[5] * u * u * u * u * u;
}
double BezierD1(const Vec6& p, double u) {
  const double t = 1 - u;
  return 5 * ((p[1] - p[0]) * t * t * t * t + 4 * (p[2] - p[1]) * u * t * t * t + 6 * (p[3] - p[2]) * u * u * t * t +
              4 * (p[4] - p[3]) * u * u * u * t + (p[5] - p[4]) * u * u * u * u);
}
double BezierD2(const Vec6& p, double u) {
  const double t = 1 - u;
  const double d0 = p[2] - 2 * p[1] + p[0], d1 = p[3] - 2 * p[2] + p[1], d2 = p[4] - 2 * p[3] + p[2], d3 = p[5] - 2 * p[4] + p[3];
  return 20 * (d0 * t * t * t + 3 * d1 * u * t * t + 3 * d2 * u * u * t + d3 * u * u * u);
}

}  // namespace

double ScaleCurviness(double k) { return 0.1 + 0.8 * k; }

BezierSegment CornerSegment(double x0, double y0, double dydx0, double x1, double y1, double dydx1, double c) {
  if (!(c >= 0 && c <= 1)) throw std::invalid_argument("Bezier corner: curviness must lie in [0, 1]");
  // Intersection of the tangents y = y0 + dydx0 (x − x0) and y = y1 + dydx1 (x − x1).
  double xc = 0.5 * (x0 + x1);
  if (std::abs(dydx0 - dydx1) > std::sqrt(std::numeric_limits<double>::epsilon()))
    xc = (y1 - y0 - x1 * dydx1 + x0 * dydx0) / (dydx0 - dydx1);
  const double yc = (xc - x1) * dydx1 + y1;
  // A corner, not an 'S': the chord is longer than either end's distance to the intersection.
  const double a = (xc - x0) * (xc - x0) + (yc - y0) * (yc - y0), b = (xc - x1) * (xc - x1) + (yc - y1) * (yc - y1);
  const double chord = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
  if (!(chord > a && chord > b))
    throw std::invalid_argument("Bezier corner from (" + std::to_string(x0) + ", " + std::to_string(y0) + ") to (" + std::to_string(x1) + ", " +
                                std::to_string(y1) + "): the end slopes do not form a corner");
  const double x0m = x0 + c * (xc - x0), y0m = y0 + c * (yc - y0);
  const double x1m = x1 + c * (xc - x1), y1m = y1 + c * (yc - y1);
  BezierSegment s;
  s.x << x0, x0m, x0m, x1m, x1m, x1;
  s.y << y0, y0m, y0m, y1m, y1m, y1;
  return s;
}

SmoothCurve::SmoothCurve(std::vector<BezierSegment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) throw std::invalid_argument("smooth curve: no segments");
  const BezierSegment& f = segments_.front();
  const BezierSegment& l = segments_.back();
  x0_ = f.x[0];
  y0_ = f.y[0];
  x1_ = l.x[5];
  y1_ = l.y[5];
  // End slopes from the first and last control-point legs (the Bézier tangents at the ends).
  dydx0_ = f.x[1] != f.x[0] ? (f.y[1] - f.y[0]) / (f.x[1] - f.x[0]) : 0;
  dydx1_ = l.x[5] != l.x[4] ? (l.y[5] - l.y[4]) / (l.x[5] - l.x[4]) : 0;
}

void SmoothCurve::Locate(double x, int& segment, double& u) const {
  segment = 0;
  while (segment + 1 < static_cast<int>(segments_.size()) && x > segments_[static_cast<size_t>(segment)].x[5]) ++segment;
  const Vec6& px = segments_[static_cast<size_t>(segment)].x;
  // x(u) increases on [0, 1]: Newton from the linear guess, safeguarded by bisection.
  double lo = 0, hi = 1;
  u = std::clamp((x - px[0]) / (px[5] - px[0]), 0.0, 1.0);
  for (int it = 0; it < 100; ++it) {
    const double f = Bezier(px, u) - x;
    if (std::abs(f) <= 1e-15 * (1 + std::abs(x))) return;
    if (f > 0) hi = u;
    else lo = u;
    const double d = BezierD1(px, u);
    double next = d != 0 ? u - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) < 1e-17) return;
    u = next;
  }
}

double SmoothCurve::Value(double x) const {
  if (x <= x0_) return y0_ + dydx0_ * (x - x0_);
  if (x >= x1_) return y1_ + dydx1_ * (x - x1_);
  int s;
  double u;
  Locate(x, s, u);
  return Bezier(segments_[static_cast<size_t>(s)].y, u);
}

double SmoothCurve::Derivative(double x) const {
  if (x <= x0_) return dydx0_;
  if (x >= x1_) return dydx1_;
  int s;
  double u;
  Locate(x, s, u);
  const BezierSegment& g = segments_[static_cast<size_t>(s)];
  return BezierD1(g.y, u) / BezierD1(g.x, u);
}

double SmoothCurve::SecondDerivative(double x) const {
  if (x <= x0_ || x >= x1_) return 0;
  int s;
  double u;
  Locate(x, s, u);
  const BezierSegment& g = segments_[static_cast<size_t>(s)];
  // d²y/dx² = (y'' x' − y' x'') / x'³ (primes: d/du).
  const double xd = BezierD1(g.x, u), yd = BezierD1(g.y, u);
  return (BezierD2(g.y, u) * xd - yd * BezierD2(g.x, u)) / (xd * xd * xd);
}

SmoothCurve SmoothCurve::Inverse() const {
  if (dydx0_ == 0 || dydx1_ == 0)
    throw std::invalid_argument("smooth curve: a curve with a flat end has no inverse there (e.g. force-velocity with concentric_slope_at_vmax = 0)");
  std::vector<BezierSegment> swapped;
  for (const BezierSegment& s : segments_) swapped.push_back({s.y, s.x});
  return SmoothCurve(swapped);
}

}  // namespace msk
