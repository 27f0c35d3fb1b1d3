#include "msk/path/wrap_surface.hpp"

#include "path/internal/cylinder_contact.hpp"
#include "path/internal/ellipse_section.hpp"
#include "path/internal/opensim_torus_point.hpp"
#include "path/internal/pending_slide.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace msk {
namespace {

using internal::AroundSection;
using internal::PlanePath;
using internal::Wrap2Pi;

// Around a circle of radius R at the origin of a plane, from the external points a and b: the
// tangent point of each and the arc between them going counter-clockwise (dir = +1) or
// clockwise (dir = −1). Returns the arc angle (0 … 2π) and the tangent points.
double CircleWrap(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double R, int dir, Eigen::Vector2d& ta, Eigen::Vector2d& tb) {
  const double da = a.norm(), db = b.norm();
  const double ga = std::acos(std::clamp(R / da, -1.0, 1.0)), gb = std::acos(std::clamp(R / db, -1.0, 1.0));
  const double aa = std::atan2(a.y(), a.x()), ab = std::atan2(b.y(), b.x());
  // Leaving a in direction dir, the tangent point is ahead of a by ga; arriving at b, behind by gb.
  const double t1 = aa + dir * ga, t2 = ab - dir * gb;
  ta = R * Eigen::Vector2d(std::cos(t1), std::sin(t1));
  tb = R * Eigen::Vector2d(std::cos(t2), std::sin(t2));
  return Wrap2Pi(dir * (t2 - t1));
}

}  // namespace

WrapSolution WrapOverSphere(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double R, int axis, int sign) {
  WrapSolution w;
  if (p1.norm() < R || p2.norm() < R) {
    w.status = WrapStatus::kInside;
    return w;
  }
  // The segment p(l) = p2 + l (p1 − p2) cuts the sphere when both roots lie in (0, 1).
  const Eigen::Vector3d d = p1 - p2;
  const double A = d.squaredNorm(), B = 2 * p2.dot(d), C = p2.squaredNorm() - R * R, disc = B * B - 4 * A * C;
  const bool cuts = disc > 0 && [&] {
    const double l1 = (-B + std::sqrt(disc)) / (2 * A), l2 = (-B - std::sqrt(disc)) / (2 * A);
    return l1 > 0 && l1 < 1 && l2 > 0 && l2 < 1;
  }();
  if (!cuts) return w;  // spheres wrap only what cuts them (the MoBL-ARMS spheres are unconstrained)
  // The shortest path lies in the plane through the centre and both points.
  Eigen::Vector3d n = p1.cross(p2);
  if (n.norm() < 1e-12 * p1.norm() * p2.norm()) return w;  // through the centre: undefined side
  n.normalize();
  const Eigen::Vector3d e1 = p1.normalized(), e2 = n.cross(e1);
  const Eigen::Vector2d a(p1.dot(e1), p1.dot(e2)), b(p2.dot(e1), p2.dot(e2));
  Eigen::Vector2d ta, tb, ua, ub;
  const double ccw = CircleWrap(a, b, R, +1, ta, tb), cw = CircleWrap(a, b, R, -1, ua, ub);
  int dir = ccw <= cw ? 1 : -1;
  if (sign != 0) {  // a constrained sphere takes the side whose arc midpoint is on the allowed half
    const Eigen::Vector2d& m1 = dir > 0 ? ta : ua;
    const double half = (dir > 0 ? ccw : cw) / 2, ang = std::atan2(m1.y(), m1.x()) + dir * half;
    const Eigen::Vector3d mid = R * (std::cos(ang) * e1 + std::sin(ang) * e2);
    if (internal::SignOf(mid[axis]) != sign) dir = -dir;
  }
  const Eigen::Vector2d& r1 = dir > 0 ? ta : ua;
  const Eigen::Vector2d& r2 = dir > 0 ? tb : ub;
  w.r1 = r1.x() * e1 + r1.y() * e2;
  w.r2 = r2.x() * e1 + r2.y() * e2;
  w.surface_length = R * (dir > 0 ? ccw : cw);
  w.status = WrapStatus::kMandatory;
  return w;
}

WrapSolution WrapOverCylinder(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double R, double length, int axis, int sign) {
  WrapSolution w;
  const bool constrained = sign != 0 && axis < 2;  // a quadrant along the axis constrains nothing
  const WrapStatus status = internal::CylinderContact(p1, p2, R, constrained, axis, sign);
  if (status == WrapStatus::kInside) w.status = status;
  if (status == WrapStatus::kInside || status == WrapStatus::kNoWrap) return w;
  const Eigen::Vector2d a = p1.head<2>(), b = p2.head<2>();
  // Tangent points and arc for either direction round the circle; unconstrained the shorter,
  // constrained the one whose arc runs through the allowed half. (OpenSim decides with its
  // own table and then slides the tangent points along the axis; on paths that must go the
  // long way round it can be far from the shortest path: see docs/moment_arms.md.)
  const double d1 = a.norm(), d2 = b.norm();
  Eigen::Vector2d ta, tb, ua, ub;
  const double ccw = CircleWrap(a, b, R, +1, ta, tb), cw = CircleWrap(a, b, R, -1, ua, ub);
  int dir = ccw <= cw ? 1 : -1;
  if (constrained) {
    auto mid_on_allowed = [&](int dr) {
      const Eigen::Vector2d& st = dr > 0 ? ta : ua;
      const double half_arc = (dr > 0 ? ccw : cw) / 2, ang = std::atan2(st.y(), st.x()) + dr * half_arc;
      const Eigen::Vector2d m(std::cos(ang), std::sin(ang));
      return internal::SignOf(m[axis]) == sign;
    };
    const bool ok_ccw = mid_on_allowed(+1), ok_cw = mid_on_allowed(-1);
    if (ok_ccw != ok_cw) dir = ok_ccw ? 1 : -1;
  }
  const Eigen::Vector2d r1 = dir > 0 ? ta : ua, r2 = dir > 0 ? tb : ub;
  const double theta = dir > 0 ? ccw : cw;
  const double arc = R * theta;
  // Unrolled, tangent lines and helix are one straight line: planar length s, rise Δz.
  const double s1 = std::sqrt(std::max(d1 * d1 - R * R, 0.0)), s2 = std::sqrt(std::max(d2 * d2 - R * R, 0.0));
  const double s = s1 + arc + s2, dz = p2.z() - p1.z();
  const double z1 = p1.z() + (s > 0 ? dz * s1 / s : 0.0), z2 = p1.z() + (s > 0 ? dz * (s1 + arc) / s : dz);
  w.r1 = Eigen::Vector3d(r1.x(), r1.y(), z1);
  w.r2 = Eigen::Vector3d(r2.x(), r2.y(), z2);
  const double half = length / 2;
  if ((w.r1.z() < -half || w.r1.z() > half) && (w.r2.z() < -half || w.r2.z() > half)) return WrapSolution{};
  w.surface_length = std::sqrt(arc * arc + (z2 - z1) * (z2 - z1));
  w.status = status;
  return w;
}

WrapSolution WrapOverEllipsoid(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& semi, int axis, int sign, WrapHint* hint,
                               bool local) {
  WrapSolution w;
  const Eigen::Vector3d D = semi.cwiseProduct(semi).cwiseInverse();
  if (p1.dot(D.cwiseProduct(p1)) - 1 < -1e-4 || p2.dot(D.cwiseProduct(p2)) - 1 < -1e-4) {
    w.status = WrapStatus::kInside;
    return w;
  }
  // Only a segment that cuts the ellipsoid wraps (constrained or not).
  const Eigen::Vector3d d = p1 - p2;
  const double A = d.dot(D.cwiseProduct(d)), B = 2 * p2.dot(D.cwiseProduct(d)), C = p2.dot(D.cwiseProduct(p2)) - 1, disc = B * B - 4 * A * C;
  if (!(disc > 0)) return w;
  const double l1 = (-B + std::sqrt(disc)) / (2 * A), l2 = (-B - std::sqrt(disc)) / (2 * A);
  if (!(l1 > 0 && l1 < 1 && l2 > 0 && l2 < 1)) return w;
  // The shortest of the plane-section paths, over the rotation φ of the plane about p1p2.
  const Eigen::Vector3d u = (p2 - p1).normalized();
  Eigen::Vector3d n0 = u.unitOrthogonal(), n1 = u.cross(n0);
  auto side = [&](double phi) { return Eigen::Vector3d(std::cos(phi) * n0 + std::sin(phi) * n1); };
  auto allowed = [&](const PlanePath& pp) { return pp.valid && (sign == 0 || internal::SignOf(pp.mid[axis]) == sign); };
  const int grid = 24;
  double best_phi = 0;
  PlanePath best;
  const bool use_hint = local && hint && hint->valid;
  if (use_hint) {
    best_phi = hint->phi;
    best = AroundSection(p1, p2, D, u, side(best_phi));
  } else {
    for (int i = 0; i < grid; ++i) {
      const double phi = 2 * M_PI * i / grid;
      const PlanePath pp = AroundSection(p1, p2, D, u, side(phi));
      if (allowed(pp) && pp.length < best.length) {
        best = pp;
        best_phi = phi;
      }
    }
  }
  if (!best.valid) {  // no allowed side: take the shortest regardless (a constraint cannot be met)
    for (int i = 0; i < grid; ++i) {
      const double phi = 2 * M_PI * i / grid;
      const PlanePath pp = AroundSection(p1, p2, D, u, side(phi));
      if (pp.valid && pp.length < best.length) {
        best = pp;
        best_phi = phi;
      }
    }
    if (!best.valid) return w;
  }
  // Golden-section refinement inside the neighbouring grid cells.
  const double cell = use_hint ? 0.02 : 2 * M_PI / grid;
  double lo = best_phi - cell, hi = best_phi + cell;
  const double gr = (std::sqrt(5.0) - 1) / 2;
  auto f = [&](double phi) {
    const PlanePath pp = AroundSection(p1, p2, D, u, side(phi));
    return allowed(pp) || sign == 0 ? pp : PlanePath{};
  };
  double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
  PlanePath f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < (use_hint ? 16 : 24); ++it) {  // brackets of 1e-5 / 3e-6 rad: length errors below 1e-12 m
    if (f1.length < f2.length) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - gr * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + gr * (hi - lo);
      f2 = f(x2);
    }
  }
  const PlanePath& r = f1.length < f2.length ? f1 : f2;
  const PlanePath& use = r.length < best.length ? r : best;
  if (hint) {
    hint->phi = r.length < best.length ? (f1.length < f2.length ? x1 : x2) : best_phi;
    hint->valid = true;
  }
  w.r1 = use.r1;
  w.r2 = use.r2;
  w.surface_length = use.arc;
  w.status = WrapStatus::kMandatory;
  return w;
}

namespace {

// The torus's tube at the segment p1p2 as a cylinder (WrapOverTorus): its frame from the
// torus's, p_cyl = R (p − c). False where the segment wraps nowhere.
bool TubeFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double outer, int axis, int sign, PathConvention convention, Eigen::Matrix3d& R,
               Eigen::Vector3d& c) {
  // The point of the line p1p2 nearest the torus's centre circle (radius `outer`, z = 0),
  // searched from each end point (the distance has several minima), the constrained side
  // preferred; then the segment wraps, on the side facing the hole, over the tube (radius
  // `inner`) taken as a cylinder tangent to the circle at the point of the circle beside it.
  // OpenSim's conventions take the point where OpenSim's own search stops instead
  // (internal/opensim_torus_point.hpp): a different point, and the lengths users compare with.
  const Eigen::Vector3d dir = p2 - p1;
  const double L = dir.norm();
  if (!(L > 0)) return false;
  const Eigen::Vector3d n = dir / L;
  auto dist2 = [&](const Eigen::Vector3d& x) { return x.squaredNorm() + outer * outer - 2 * outer * x.head<2>().norm(); };
  auto downhill = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& dn) {
    double u = 0, step = 0.05 * L, f = dist2(from);
    // After a move the neighbour behind is the point just left, whose value is known: only the
    // one ahead is evaluated (the same decisions as evaluating both, half the work).
    int moved = 0;  // +1 / −1 after a move by +step / −step at the current step size, else 0
    double f_behind = f;
    for (int it = 0; it < 200 && step > 1e-9 * L; ++it) {
      const double fp = moved < 0 ? f_behind : dist2(from + (u + step) * dn);
      const double fm = moved > 0 ? f_behind : dist2(from + (u - step) * dn);
      if (fp < f && fp <= fm) {
        f_behind = f;
        u += step;
        f = fp;
        moved = +1;
      } else if (fm < f) {
        f_behind = f;
        u -= step;
        f = fm;
        moved = -1;
      } else {
        step *= 0.5;
        moved = 0;
      }
    }
    return Eigen::Vector3d(from + u * dn);
  };
  const bool as_opensim = convention != PathConvention::kShortest;
  const Eigen::Vector3d a1 = as_opensim ? internal::OpenSimTorusSearchPoint(p1, p2, outer) : downhill(p1, n);
  const Eigen::Vector3d a2 = as_opensim ? internal::OpenSimTorusSearchPoint(p2, p1, outer) : downhill(p2, -n);
  const double f1 = dist2(a1), f2 = dist2(a2);
  const Eigen::Vector3d* best = f1 < f2 ? &a1 : &a2;
  if (sign != 0) {
    const bool ok1 = internal::SignOf(a1[axis]) == sign, ok2 = internal::SignOf(a2[axis]) == sign;
    if (ok1 && ok2) best = f1 < f2 ? &a1 : &a2;
    else if (ok1) best = &a1;
    else if (ok2) best = &a2;
    else return false;
  }
  const double rho = best->head<2>().norm();
  if (!(rho > 0)) return false;
  c = Eigen::Vector3d(best->x() * outer / rho, best->y() * outer / rho, 0);
  // Cylinder frame at c: x towards the hole (−c), z along the circle's tangent, y = z × x.
  const Eigen::Vector3d ex = -c.normalized(), ez = ex.cross(Eigen::Vector3d(0, 0, -1)).normalized(), ey = ez.cross(ex);
  R << ex.transpose(), ey.transpose(), ez.transpose();  // torus → cylinder
  return true;
}

constexpr double kTubeLength = 1e4;  // OpenSim's CYL_LENGTH: the tube's cylinder never ends

}  // namespace

namespace internal {

PendingSlide PlaceTorusAsOpenSim(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double inner, double outer, int axis, int sign,
                                 bool single_wrap) {
  Eigen::Matrix3d R;
  Eigen::Vector3d c;
  if (!TubeFrame(p1, p2, outer, axis, sign, PathConvention::kOpenSim, R, c)) return Unwrapped();
  // The tube wraps like a cylinder constrained to its hole side, by OpenSim's own cylinder rule
  // (tangency solved when the path has other wraps).
  PendingSlide s = PlaceCylinderAsOpenSim(R * (p1 - c), R * (p2 - c), inner, kTubeLength, 0, +1, !single_wrap);
  if (s.status != WrapStatus::kMandatory && s.status != WrapStatus::kWrapped) return Unwrapped();
  s.status = WrapStatus::kWrapped;  // a torus competes on the length it adds, like a constrained wrap
  s.tube = true;
  s.R = R;
  s.c = c;
  return s;
}

double TubeAddedPathAtLeast(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double inner, double outer) {
  // The distance from p to the tangent at c = outer·(cos φ, sin φ, 0) is √(p_z² + (ρ_p cos(φ − φ_p) − outer)²).
  auto tangent = [&](const Eigen::Vector3d& p) {
    const double in_plane = std::max(0.0, outer - p.head<2>().norm());
    return std::sqrt(std::max(0.0, p.z() * p.z() + in_plane * in_plane - inner * inner));
  };
  return tangent(p1) + tangent(p2);
}

}  // namespace internal

WrapSolution WrapOverTorus(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double inner, double outer, int axis, int sign, bool single_wrap,
                           PathConvention convention) {
  if (convention != PathConvention::kShortest)
    return internal::FinishSlide(internal::PlaceTorusAsOpenSim(p1, p2, inner, outer, axis, sign, single_wrap));
  Eigen::Matrix3d R;
  Eigen::Vector3d c;
  if (!TubeFrame(p1, p2, outer, axis, sign, convention, R, c)) return WrapSolution{};
  WrapSolution s = WrapOverCylinder(R * (p1 - c), R * (p2 - c), inner, kTubeLength, 0, +1);
  if (s.status != WrapStatus::kMandatory && s.status != WrapStatus::kWrapped) return WrapSolution{};
  s.r1 = R.transpose() * s.r1 + c;
  s.r2 = R.transpose() * s.r2 + c;
  s.status = WrapStatus::kWrapped;  // a torus competes on the length it adds, like a constrained wrap
  return s;
}

WrapSolution WrapOver(const WrapObject& o, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, WrapHint* hint, bool local, bool single_wrap,
                      PathConvention convention, bool undefined_as_shortest, const EllipsoidFan* about, EllipsoidFan* record) {
  const int axis = o.quadrant.axis, sign = o.quadrant.sign;
  switch (o.shape) {
    case WrapShape::kSphere: {
      WrapSolution s = WrapOverSphere(p1, p2, o.radius, axis, sign);
      // OpenSim's sphere reports a segment that cuts it as a mandatory wrap only when it is
      // constrained and an end lies on the allowed side; otherwise the wrap competes with the
      // path's other segments on the length it adds.
      const bool mandatory = sign != 0 && (internal::SignOf(p1[axis]) == sign || internal::SignOf(p2[axis]) == sign);
      if (convention != PathConvention::kShortest && s.status == WrapStatus::kMandatory && !mandatory) s.status = WrapStatus::kWrapped;
      return s;
    }
    case WrapShape::kCylinder:
      if (convention != PathConvention::kShortest) return WrapOverCylinderAsOpenSim(p1, p2, o.radius, o.length, axis, sign, !single_wrap);
      return WrapOverCylinder(p1, p2, o.radius, o.length, axis, sign);
    case WrapShape::kEllipsoid:
      if (convention != PathConvention::kShortest)
        return WrapOverEllipsoidAsOpenSim(p1, p2, o.dimensions, axis, sign, undefined_as_shortest, about, record);
      return WrapOverEllipsoid(p1, p2, o.dimensions, axis, sign, hint, local);
    case WrapShape::kTorus:
      return WrapOverTorus(p1, p2, o.inner_radius, o.outer_radius, axis, sign, single_wrap, convention);
  }
  return WrapSolution{};
}

namespace internal {

bool PlaceWithPendingSlide(const WrapObject& o, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, PathConvention convention,
                           PendingSlide& pending) {
  if (convention == PathConvention::kShortest) return false;
  if (o.shape == WrapShape::kCylinder) pending = PlaceCylinderAsOpenSim(p1, p2, o.radius, o.length, o.quadrant.axis, o.quadrant.sign, true);
  else if (o.shape == WrapShape::kTorus)
    pending = PlaceTorusAsOpenSim(p1, p2, o.inner_radius, o.outer_radius, o.quadrant.axis, o.quadrant.sign, false);
  else return false;
  return true;
}

}  // namespace internal

}  // namespace msk
