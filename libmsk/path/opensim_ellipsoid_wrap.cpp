// An ellipsoid wrap placed the way OpenSim 4.6 places it (its WrapEllipsoid "hybrid" method,
// re-derived from the procedure its source describes and checked against its lengths; docs/moment_arms.md).
// OpenSim does not search for the shortest path: it takes the plane through both end points and
// one surface point c1, found from the chord the straight segment cuts through the ellipsoid —
// the surface point nearest the chord's crossing of the coordinate plane most nearly
// perpendicular to the segment ("Frans" technique), or the averaged direction from the chord's
// points to their nearest surface points ("fan"), blended between the two by how closely the
// segment follows an axis. The tangent points in that plane come from OpenSim's damped Newton
// search started at c1, and the surface length from its polyline swept about the point where the
// plane meets the axis most nearly normal to it, the short way round unless a constrained wrap's
// first step turns back. Not the shortest path, but the length OpenSim reports, which is what
// users compare with.

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "msk/path/wrap_surface.hpp"
#include "path/internal/cylinder_contact.hpp"
#include "path/internal/ellipsoid_fan.hpp"
#include "path/internal/ellipsoid_nearest_point.hpp"
#include "path/internal/step_count.hpp"
#include "path/internal/within.hpp"

namespace msk {
namespace {

using internal::GemsNearestOnEllipsoid;

constexpr double kBlendMin = 0.7073;       // |cos| of the segment with its nearest axis: below, fan only
constexpr double kBlendMax = 0.9;          // above, Frans only
constexpr double kBoundaryBlend = 0.3;     // Frans faded out where its chord point nears a chord end
constexpr double kSegment = 0.001;         // OpenSim's surface polyline step (m)
// How far (normalized units, the mean semi-axis 1) a chord may lie from the one a recorded fan
// was taken over for the fan's first-order form to stand in. A step of 1e-6 rad moves it by
// about 1e-5, where the form's error is about 5e-10 of the sum; at this bound it is up to 5e-8
// (measured on tests/msk/path/ellipsoid_fan_test.cpp's chords), and being second order it
// cancels in a central difference.
constexpr double kFanNear = 1e-4;

// The tangent point from p on the section of the ellipsoid (semi-axes a, centre 0) by the plane
// n·x + n4 = 0, sought from `r` as OpenSim seeks it: four residuals (in the plane, on the
// surface, and the tangent plane at r through p, with the tangent plane's offset d as a fourth
// unknown), reduced by a Levenberg–Marquardt step, damped by α ×4 until the sum of squares falls
// and then stretched ×2 while it keeps falling, until it is below 1e-8 or after 50 steps. It
// converges to whichever of the two tangent points the start leads to. Normalized coordinates.
void TangentPointAsOpenSim(double pe, Eigen::Vector3d& r, const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& n, double n4) {
  if (std::abs(pe) < 1e-4) {  // p on the surface
    r = p;
    return;
  }
  const Eigen::Vector3d a2 = a.cwiseProduct(a);
  double d = -2 * r.cwiseQuotient(a2).dot(r);
  // nr is the surface normal 2 r / a² at the last residuals' r; the Jacobian takes it and 2·nr
  // for 4 r / a² (the same bits: a factor of two only moves the exponent, short of underflow
  // below 1e-307 in these unit-sized coordinates), and 2 p / a² and p's direction do not
  // change, so they are divided out once instead of in every step.
  Eigen::Vector3d nr;
  auto residuals = [&]() {
    nr = 2 * r.cwiseQuotient(a2);
    return Eigen::Vector4d(n.dot(r) + n4, r.cwiseQuotient(a).squaredNorm() - 1, nr.dot(r) + d, nr.dot(p) + d);
  };
  const Eigen::Vector3d np = 2 * p.cwiseQuotient(a2), p_direction = p.normalized();
  Eigen::Vector4d e = residuals();
  double ssq = e.squaredNorm(), ssqo = ssq, alpha = 0.01;
  for (int it = 0; ssq > 1e-8 && it < 50; ++it) {
    Eigen::Matrix4d Jt;  // row k: the residuals' derivatives by unknown k (x, y, z, d)
    for (int k = 0; k < 3; ++k) Jt.row(k) << n[k], nr[k], 2 * nr[k], np[k];
    Jt.row(3) << 0, 0, 1, 1;
    const double pcos = (p - r).normalized().dot(p_direction);
    const double damp = pcos > 0.1 ? 1 - std::pow(pcos, 100) : 1;
    const Eigen::Vector4d v = -Jt * e;
    Eigen::Matrix4d H = Jt * Jt.transpose();
    const Eigen::Vector4d diag = H.diagonal();
    Eigen::Vector4d step = Eigen::Vector4d::Zero();
    // Damped steps, each added to the last, until the sum of squares falls (÷16 as ×1/16: the same bits).
    for (int k = 0; ssq >= ssqo && k < 1000; ++k) {
      for (int i = 0; i < 4; ++i) H(i, i) = diag[i] * (1 + alpha);
      step = damp * H.inverse() * v * 0.0625;
      r += step.head<3>();
      d += step[3];
      e = residuals();
      ssqo = ssq;
      ssq = e.squaredNorm();
      alpha *= 4;
    }
    alpha /= 8;
    // Then the same step, doubled, while the sum keeps falling; the last (rising) one taken back.
    double fakt = 0.5;
    for (int k = 0; ssq <= ssqo && k < 1000; ++k) {
      fakt *= 2;
      r += fakt * step.head<3>();
      d += fakt * step[3];
      e = residuals();
      ssqo = ssq;
      ssq = e.squaredNorm();
    }
    r -= fakt * step.head<3>();
    d -= fakt * step[3];
    e = residuals();
    ssq = ssqo = e.squaredNorm();
  }
}

// OpenSim's surface path from r1 to r2 in the plane n·x + n4 = 0: the angle between them seen
// from a0, where the plane meets the coordinate axis most nearly along n, split into steps of
// about 1 mm of chord (at most 499), each ray from a0 met with the surface, and the polyline
// summed — under 180° (the short way seen from a0), or with `far` the rest of the turn. Returns
// the length and, in w1 / w2, the polyline's second and second-to-last points (r1 / r2 when the
// chord is under 2 mm and there are none). Normalized coordinates; `unit` is 1 mm in them.
double SurfacePathAsOpenSim(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, const Eigen::Vector3d& a, const Eigen::Vector3d& n, double n4,
                            double unit, bool far, Eigen::Vector3d& w1, Eigen::Vector3d& w2, int& points) {
  const double chord = (r2 - r1).norm();
  w1 = r2;
  w2 = r1;
  points = 2;
  // Tangent points that are NaN (OpenSim's undefined case, handled by the caller) give a NaN
  // chord: returned as it is.
  if (!(chord >= unit)) return chord;
  const int segments = internal::StepCount(chord / unit, 499);
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) > std::abs(n[k])) k = i;
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero();
  a0[k] = -n4 / n[k];
  const Eigen::Vector3d e1 = (r1 - a0).normalized(), e2 = (r2 - a0).normalized();
  const double phi0 = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
  const double dphi = far ? -(2 * M_PI - phi0) / segments : phi0 / segments;
  const Eigen::Vector3d ez = e1.cross(e2).normalized(), ey = ez.cross(e1);
  const Eigen::Vector3d f2 = a0.cwiseQuotient(a);
  const double cc = f2.squaredNorm() - 1;
  double length = 0;
  Eigen::Vector3d prev = r1;
  for (int i = 1; i < segments; ++i) {
    const Eigen::Vector3d ray = std::cos(i * dphi) * e1 + std::sin(i * dphi) * ey;
    const Eigen::Vector3d f1 = ray.cwiseQuotient(a);
    const double aa = f1.squaredNorm(), bb = 2 * f1.dot(f2);
    const double disc = bb * bb - 4 * aa * cc;
    if (disc < 0) return std::numeric_limits<double>::quiet_NaN();  // a ray misses: OpenSim's NaN
    const Eigen::Vector3d s = a0 + (-bb + std::sqrt(disc)) / (2 * aa) * ray;
    if (i == 1) w1 = s;
    if (i == segments - 1) w2 = s;
    length += (s - prev).norm();
    prev = s;
  }
  points = segments + 1;
  return length + (r2 - prev).norm();
}

}  // namespace

WrapSolution WrapOverEllipsoidAsOpenSim(const Eigen::Vector3d& p1_m, const Eigen::Vector3d& p2_m, const Eigen::Vector3d& semi_m, int axis, int sign,
                                        bool undefined_as_shortest, const EllipsoidFan* about, EllipsoidFan* record) {
  WrapSolution w;
  // OpenSim works in coordinates scaled so that the mean semi-axis is 1; its tolerances are in them.
  const double factor = 3.0 / semi_m.sum();
  const Eigen::Vector3d p1 = factor * p1_m, p2 = factor * p2_m, semi = factor * semi_m;
  const Eigen::Vector3d D = semi.cwiseProduct(semi).cwiseInverse();
  const double p1e = p1.dot(D.cwiseProduct(p1)) - 1, p2e = p2.dot(D.cwiseProduct(p2)) - 1;
  if (p1e < -1e-4 || p2e < -1e-4) {
    w.status = WrapStatus::kInside;
    return w;
  }
  if (std::abs(p1.normalized().dot(p2.normalized()) - 1) < 1e-4) return w;  // both ends in one direction from the centre
  // Only a segment that cuts the ellipsoid wraps; r1, r2 are where it enters and leaves.
  const Eigen::Vector3d d = p1 - p2;
  const double A = d.dot(D.cwiseProduct(d)), B = 2 * p2.dot(D.cwiseProduct(d)), C = p2.dot(D.cwiseProduct(p2)) - 1, disc = B * B - 4 * A * C;
  if (disc < 0) return w;
  const double l1 = (-B + std::sqrt(disc)) / (2 * A), l2 = (-B - std::sqrt(disc)) / (2 * A);
  if (!(l1 > 0 && l1 < 1 && l2 > 0 && l2 < 1)) return w;
  const Eigen::Vector3d x1 = p2 + l1 * d, x2 = p2 + l2 * d, chord = x2 - x1;

  // Frans: along the axis the segment most nearly follows, the chord point with x_best = 0 and
  // its nearest point in that plane (OpenSim finds it for every axis and keeps this one's).
  const Eigen::Vector3d mu = d.normalized().cwiseAbs();
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (mu[k] > mu[best]) best = k;
  const double t_best = -x1[best] / chord[best];
  Eigen::Vector3d c1 = chord[best] != 0 ? GemsNearestOnEllipsoid(semi, x1 + t_best * chord, best) : Eigen::Vector3d(x1);
  double m = mu[best];
  if (m > kBlendMin) {
    double s = 1;
    if (t_best < 0 || t_best > 1) s = 0;
    else if (t_best < kBoundaryBlend) s = t_best / kBoundaryBlend;
    else if (t_best > 1 - kBoundaryBlend) s = (1 - t_best) / kBoundaryBlend;
    if (s < 1) m = kBlendMin + s * (m - kBlendMin);
  }
  double fan_weight = -1;  // unset
  if (m < kBlendMax) {
    // Fan: the mean direction from chord points to their nearest surface points, one unit from the chord's midpoint.
    // At a moment arm's step the chord has moved by micrometres from the pose's: the fan to first
    // order about the pose's (its error, second order, cancels in a central difference).
    Eigen::Vector3d sum;
    if (about && about->valid && internal::Within(about->x1, x1, kFanNear) && internal::Within(about->chord, chord, kFanNear)) {
      sum = internal::FanNear(*about, x1, chord);
    } else {
      const EllipsoidFan f = internal::OpenSimFan(semi, x1, chord, record != nullptr);
      sum = f.sum;
      if (record) *record = f;
    }
    const Eigen::Vector3d fan = GemsNearestOnEllipsoid(semi, x1 + 0.5 * chord + sum.normalized());
    if (m <= kBlendMin) {
      c1 = fan;
      fan_weight = 1;
    } else {
      const double tt = (m - kBlendMin) / (kBlendMax - kBlendMin);
      c1 = GemsNearestOnEllipsoid(semi, tt * c1 + (1 - tt) * fan);
      fan_weight = 1 - tt;
    }
  }
  // A constrained wrap mirrors c1 onto the allowed side (where the tangent-point search starts),
  // then pulls it towards the plane x_axis = 0 by the fan's weight (the plane's third point).
  Eigen::Vector3d start = c1;
  if (sign != 0 && internal::SignOf(c1[axis]) != sign) {
    c1[axis] = -c1[axis];
    start = c1;
    if (fan_weight < 0) fan_weight = 1 - (m - kBlendMin) / (kBlendMax - kBlendMin);
    fan_weight = std::min(fan_weight, 1.0);
    if (fan_weight > 0) {
      c1[axis] *= 1 - fan_weight;
      c1 = GemsNearestOnEllipsoid(semi, c1);
    }
  }
  // The plane through p1, p2 and c1; the tangent points in it sought from the start point.
  const Eigen::Vector3d n = d.cross(p1 - c1).normalized();
  const double n4 = -n.dot(c1);
  Eigen::Vector3d r1 = start, r2 = start;
  TangentPointAsOpenSim(p1e, r1, p1, semi, n, n4);
  TangentPointAsOpenSim(p2e, r2, p2, semi, n, n4);
  // The surface path, the short way seen from a0 unless a constrained wrap's first or last
  // step turns back towards its end point.
  const double unit = kSegment * factor;
  Eigen::Vector3d w1, w2;
  int points;
  double length = SurfacePathAsOpenSim(r1, r2, semi, n, n4, unit, false, w1, w2, points);
  if (sign != 0 && points > 2 && ((p1 - r1).normalized().dot((w1 - r1).normalized()) > 0 || (p2 - r2).normalized().dot((w2 - r2).normalized()) > 0))
    length = SurfacePathAsOpenSim(r1, r2, semi, n, n4, unit, true, w1, w2, points);
  // Where OpenSim's polyline is undefined (a0 outside the section, some ray missing the surface)
  // it reports NaN; asked to, the shortest wrap stands in, finite and smooth across that region.
  if (!std::isfinite(length) && undefined_as_shortest) return WrapOverEllipsoid(p1_m, p2_m, semi_m, axis, sign);
  w.r1 = r1 / factor;
  w.r2 = r2 / factor;
  w.surface_length = length / factor;
  w.status = WrapStatus::kMandatory;
  return w;
}

}  // namespace msk
