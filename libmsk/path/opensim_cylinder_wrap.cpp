// A cylinder wrap placed the way OpenSim 4.6 places it (its WrapCylinder procedure, re-derived
// here from the behaviour measured against it; docs/moment_arms.md): preliminary tangent points
// in the cross-section of each end point, the side picked from the quadrant by OpenSim's table,
// the tangent points slid along the axis onto the plane through both end points and an apex on
// the cylinder, and the surface path a helix of length √((Rθ)² + Δz²), its turn taken the long
// way by OpenSim's rule. With more than one wrap on the path OpenSim then slides the tangent
// points towards tangency, 1.5× over-relaxed, until the line meets the helix's first 2 mm chord
// within 0.1° or 100 slides have been made (not at all on a helix under 4 mm): reproduced as
// such, since where it stops moves the contacts and so the moment arms. Not the shortest path,
// but the length OpenSim reports, which is what users compare with.

#include <algorithm>
#include <cmath>

#include "msk/path/wrap_surface.hpp"
#include "path/internal/cylinder_contact.hpp"
#include "path/internal/pending_slide.hpp"
#include "path/internal/step_count.hpp"

namespace msk {
namespace {

using internal::SignOf;

const Eigen::Vector3d kAxis(0, 0, 1);

Eigen::Vector3d OnAxis(const Eigen::Vector3d& p) { return Eigen::Vector3d(0, 0, p.z()); }

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
}

// The two points where the lines from p touch the circle of radius R in p's cross-section.
void TangentCandidates(const Eigen::Vector3d& p, double R, Eigen::Vector3d& a, Eigen::Vector3d& b, double& dist) {
  const Eigen::Vector3d c = OnAxis(p);
  Eigen::Vector3d v = p - c;
  dist = v.norm();
  v /= dist;
  const Eigen::Vector3d foot = c + (R * R / dist) * v;  // where the chord of contact crosses the radius
  const double half = std::sqrt(std::max(R * R - std::pow(R * R / dist, 2), 0.0));
  const Eigen::Vector3d u = kAxis.cross(v);
  a = foot + half * u;
  b = foot - half * u;
}

// OpenSim's turn from r1 to r2 about the axis: θ, the signed angle from r1's radius to r2's (in
// (−π, π]), or going the long way −(2π − θ) — the long way round when θ > 0 but one and a half
// turns when θ < 0, which is what OpenSim 4.6 reports (SUP, docs/moment_arms.md).
double Turn(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, bool long_way) {
  const double theta = std::atan2(r1.x() * r2.y() - r1.y() * r2.x(), r1.x() * r2.x() + r1.y() * r2.y());
  return long_way ? -(2 * M_PI - theta) : theta;
}


// OpenSim's test that two lines are more than 0.1° apart, cos(α − ω) = dot / √norms2 < cos 0.1°,
// decided without its square root and division wherever their rounding cannot matter: the
// squares' ratio dot² / (cos² · norms2) is within 1e-15 of its exact value, so that outside
// 1 ± 1e-12 the rounded quotient falls on the same side of the threshold as the exact one. Only
// nearer than that (and at zero or non-finite norms) is the quotient formed, exactly as OpenSim
// forms it. The slide iterates this test up to 100 times per end, and the square root and
// division were most of its latency.
bool Apart(double dot, double norms2, double cos_threshold, double cos_threshold2) {
  if (dot <= 0 && norms2 > 0) return true;  // cos ≤ 0 < cos 0.1°
  if (norms2 > 1e-200 && norms2 < 1e200 && dot < 1e100) {
    const double lhs = dot * dot, rhs = cos_threshold2 * norms2;
    if (lhs < rhs * (1 - 1e-12)) return true;
    if (lhs > rhs * (1 + 1e-12)) return false;
  }
  return dot / std::sqrt(norms2) < cos_threshold;
}

// OpenSim's tangency slide on multi-wrap paths: the helix from r1 to r2 is cut into 2 mm chords;
// where the line from an end point meets the first chord at an angle to the axis more than 0.1°
// off the chord's, the tangent point moves along the axis 1.5 times the way to where that line,
// carried on to the chord's far end, passes its surface line; r1 first, then r2 against the helix
// point of the r1 just moved; then the helix is redone, at most 100 times. A helix under 4 mm has
// one chord and is not slid at all.
void SlideTowardsTangency(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double R, double turn, Eigen::Vector3d& r1, Eigen::Vector3d& r2) {
  // Only heights change: the tangent points slide along their surface lines, and the helix's
  // first and last chord points keep their radii while the chord count stays. So each end's
  // horizontal distances (end point to tangent point ρa, tangent point to chord point ρb) and
  // where the line from the end point through the chord point passes the tangent point's surface
  // line (λ along that line) are kept per chord count, and an iteration is a few flops.
  const double cos_threshold = std::cos(0.1 * M_PI / 180);
  struct End {
    const Eigen::Vector3d& p;
    Eigen::Vector3d& r;
    double rho_a = 0, rho_b = 0, lambda = 0;
    bool degenerate = false;
    void Prepare(const Eigen::Vector2d& w_xy) {
      const Eigen::Vector2d r_xy(r.x(), r.y()), p_xy(p.x(), p.y()), d = w_xy - p_xy;
      rho_a = (r_xy - p_xy).norm();
      rho_b = (w_xy - r_xy).norm();
      degenerate = !(d.squaredNorm() > 0);
      lambda = degenerate ? 0 : -(p_xy - r_xy).dot(d) / d.squaredNorm();
    }
    // |α − ω| > 0.1° for the two lines' angles α, ω to the axis, as cos(α − ω) < cos 0.1°; then
    // the tangent point moves 1.5 times the way to where the line from p through w passes.
    bool Slide(double w_z, double cos_threshold, double cos_threshold2) {
      const double dza = r.z() - p.z(), dzb = w_z - r.z();
      const double dot = dza * dzb + rho_a * rho_b, norms2 = (rho_a * rho_a + dza * dza) * (rho_b * rho_b + dzb * dzb);
      if (!Apart(dot, norms2, cos_threshold, cos_threshold2) || degenerate) return false;
      r.z() += 1.5 * (p.z() + lambda * (w_z - p.z()) - r.z());
      return true;
    }
  };
  const double cos_threshold2 = cos_threshold * cos_threshold;
  End e1{p1, r1}, e2{p2, r2};
  int chords_cached = -1, chords = 0;
  double t = 0;
  // The chord count is floor(√(arc² + dz²) / 2 mm): while arc² + dz² stays inside the squares of
  // (k + 1e-6)·2 mm and (k + 1 − 1e-6)·2 mm it is certainly k still (rounding moves the quotient
  // by 1e-16 of itself), and the square root and the divisions are skipped.
  double same_above = 1, same_below = 0;
  const double arc2 = R * turn * R * turn;
  for (int it = 0; it < 100; ++it) {
    const double z1_before = r1.z(), z2_before = r2.z();
    const double dz = r2.z() - r1.z();
    const double length2 = arc2 + dz * dz;
    if (!(length2 > same_above && length2 < same_below)) {
      chords = std::max(1, internal::StepCount(std::sqrt(length2) / 0.002, 1 << 20));
      if (chords < 2) return;
      t = 1.0 / chords;
      same_above = std::pow(0.002 * (chords + 1e-6), 2);
      same_below = chords < (1 << 20) - 1 ? std::pow(0.002 * (chords + 1 - 1e-6), 2) : 0;
    }
    if (chords != chords_cached) {
      // The helix's points at t and 1 − t: r1's radius turned by t·turn and (1 − t)·turn.
      auto rotated = [&](double angle) {
        const double c = std::cos(angle), s = std::sin(angle);
        return Eigen::Vector2d(c * r1.x() - s * r1.y(), s * r1.x() + c * r1.y());
      };
      e1.Prepare(rotated(t * turn));
      e2.Prepare(rotated((1 - t) * turn));
      chords_cached = chords;
    }
    const bool moved1 = e1.Slide(r1.z() + t * dz, cos_threshold, cos_threshold2);
    // The far end's helix point is taken from r1 as just slid (its height moved, the helix's
    // rise dz not yet): OpenSim 4.6 builds both chord points from the current r1, so the second
    // sees the first end's slide within the same iteration. Reading it from r1 before the slide
    // stopped 60 µm short of OpenSim's points (PEC12hum on PECM2, reference pose 67).
    const bool moved2 = e2.Slide(r1.z() + (1 - t) * dz, cos_threshold, cos_threshold2);
    if (!moved1 && !moved2) return;
    // Slides that round to no change leave the same state, and so will every later iteration:
    // OpenSim runs out its 100 iterations there (2 % of the slides on the benchmark's poses) and
    // ends where it is.
    if (r1.z() == z1_before && r2.z() == z2_before) return;
  }
}

}  // namespace

namespace internal {

PendingSlide PlaceCylinderAsOpenSim(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double R, double length, int axis, int sign,
                                    bool adjust_tangency) {
  PendingSlide w = Unwrapped();
  const bool constrained = sign != 0;
  w.status = internal::CylinderContact(p1, p2, R, constrained, axis, sign);
  if (w.status == WrapStatus::kInside) return w;
  if (w.status == WrapStatus::kNoWrap) return w;
  const Eigen::Vector3d d = p2 - p1;
  Eigen::Vector3d r1a, r1b, r2a, r2b;
  double d1, d2;
  TangentCandidates(p1, R, r1a, r1b, d1);
  TangentCandidates(p2, R, r2a, r2b, d2);
  const Eigen::Vector3d c1 = OnAxis(p1), c2 = OnAxis(p2);
  Eigen::Vector3d r1, r2;
  bool far_side = false, long_way = false;
  if (constrained) {
    auto on = [&](const Eigen::Vector3d& v) { return SignOf(v[axis]) == sign; };
    const double alpha = AngleBetween(r1a - c1, r2b - c2), beta = AngleBetween(r1b - c1, r2a - c2);
    // Which pair lies on the allowed side; far_side when its arc is the larger of the two.
    auto pick_ab = [&](bool far_if_alpha_larger) {  // r1a with r2b
      r1 = r1a;
      r2 = r2b;
      far_side = far_if_alpha_larger ? alpha > beta : alpha <= beta;
    };
    auto pick_ba = [&](bool far_if_alpha_larger) {  // r1b with r2a
      r1 = r1b;
      r2 = r2a;
      far_side = far_if_alpha_larger ? alpha > beta : alpha <= beta;
    };
    if (on(r1a) && on(r1b)) {
      if (on(r2a)) pick_ba(false);
      else pick_ab(true);
    } else if (on(r1a)) {
      pick_ab(true);
    } else if (on(r1b)) {
      pick_ba(false);
    } else if (on(r2a)) {
      pick_ba(false);
    } else if (on(r2b)) {
      pick_ab(true);
    } else {  // no candidate on the allowed side
      if (alpha > beta) pick_ab(true);
      else pick_ba(false);
      far_side = true;
    }
    // The wrap goes the long way when the tangent lines, summed, point against the radii.
    if (((r1 - c1) + (r2 - c2)).dot((r1 - p1) + (r2 - p2)) < 0) long_way = true;
  } else {  // the pair whose radii are closest in direction
    const Eigen::Vector3d ua = (r1a - c1).normalized(), ub = (r1b - c1).normalized(), va = (r2a - c2).normalized(), vb = (r2b - c2).normalized();
    const double k1 = ua.dot(va), k2 = ua.dot(vb), k3 = ub.dot(va), k4 = ub.dot(vb);
    if (k1 > k2 && k1 > k3 && k1 > k4) r1 = r1a, r2 = r2a;
    else if (k2 > k3 && k2 > k4) r1 = r1a, r2 = r2b;
    else if (k3 > k4) r1 = r1b, r2 = r2a;
    else r1 = r1b, r2 = r2b;
  }
  // Apex: on the cylinder, in the plane of the axis point nearest the muscle line's point at
  // the ratio of the end points' distances; the near or (far_side) the far one.
  const Eigen::Vector3d mpt = p1 + d1 / (d1 + d2) * d;
  const Eigen::Vector3d axispt = OnAxis(mpt);
  const Eigen::Vector3d n0 = (p1 - axispt).normalized().cross((p2 - axispt).normalized()).normalized();
  const Eigen::Vector3d vert = kAxis.cross(n0).normalized();
  const Eigen::Vector3d apex_a = axispt + R * vert, apex_b = axispt - R * vert;
  const bool a_nearer = (mpt - apex_a).squaredNorm() < (mpt - apex_b).squaredNorm();
  const Eigen::Vector3d apex = (a_nearer != far_side) ? apex_a : apex_b;
  // Slide each tangent point along its surface line onto the plane through p1, p2 and the apex,
  // unless that would take it past the other end point's cross-section.
  const Eigen::Vector3d n = (p1 - apex).normalized().cross((p2 - apex).normalized()).normalized();
  if (std::abs(20 * n.z()) >= 1e-5) {
    const double z1 = r1.z() - (n.dot(r1) - n.dot(p1)) / n.z(), z2 = r2.z() - (n.dot(r2) - n.dot(p1)) / n.z();
    if (std::abs(z1 - r1.z()) <= 10 + 1e-4 && std::abs(z1 - p2.z()) < std::abs(p1.z() - p2.z())) r1.z() = z1;
    if (std::abs(z2 - r2.z()) <= 10 + 1e-4 && std::abs(z2 - p1.z()) < std::abs(p2.z() - p1.z())) r2.z() = z2;
  }
  const double half = length / 2;
  if ((r1.z() < -half || r1.z() > half) && (r2.z() < -half || r2.z() > half)) {
    w.status = WrapStatus::kNoWrap;
    return w;
  }
  w.p1 = p1;
  w.p2 = p2;
  w.r1 = r1;
  w.r2 = r2;
  w.radius = R;
  w.turn = Turn(r1, r2, long_way);
  w.adjust_tangency = adjust_tangency;
  return w;
}

WrapSolution FinishSlide(const PendingSlide& pending) {
  WrapSolution w;
  w.status = pending.status;
  if (w.status != WrapStatus::kWrapped && w.status != WrapStatus::kMandatory) return w;
  w.r1 = pending.r1;
  w.r2 = pending.r2;
  const double R = pending.radius, turn = pending.turn;
  if (pending.adjust_tangency) SlideTowardsTangency(pending.p1, pending.p2, R, turn, w.r1, w.r2);
  w.surface_length = std::hypot(R * turn, w.r2.z() - w.r1.z());
  if (!pending.tube) return w;
  w.r1 = pending.R.transpose() * w.r1 + pending.c;
  w.r2 = pending.R.transpose() * w.r2 + pending.c;
  return w;
}

double AddedPathAtLeast(const PendingSlide& pending) {
  return (pending.r1 - pending.p1).head<2>().norm() + std::abs(pending.radius * pending.turn) + (pending.p2 - pending.r2).head<2>().norm();
}

}  // namespace internal

WrapSolution WrapOverCylinderAsOpenSim(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double R, double length, int axis, int sign,
                                       bool adjust_tangency) {
  return internal::FinishSlide(internal::PlaceCylinderAsOpenSim(p1, p2, R, length, axis, sign, adjust_tangency));
}

}  // namespace msk
