#include "msk/muscle/millard_curves.hpp"

#include <algorithm>
#include <initializer_list>
#include <stdexcept>

namespace msk {

SmoothCurve ActiveForceLengthCurve(const ActiveForceLengthParameters& p) {
  const double x0 = p.min_norm_active_fiber_length, x1 = p.transition_norm_fiber_length, x2 = 1.0, x3 = p.max_norm_active_fiber_length;
  const double ylow = p.minimum_value, dydx = p.shallow_ascending_slope;
  if (!(x0 >= 0 && x1 > x0 && x2 > x1 && x3 > x2))
    throw std::invalid_argument("active force-length: need 0 <= min_norm_active_fiber_length < transition_norm_fiber_length < 1 < max_norm_active_fiber_length");
  if (!(dydx >= 0 && dydx < (1 - ylow) / (x2 - x1)))
    throw std::invalid_argument("active force-length: shallow_ascending_slope out of range");
  const double c = ScaleCurviness(1.0);  // the active curve always uses full curviness
  const double delta = 0.05 * x2;        // half-width of the plateau's shoulder
  const double xs = x2 - delta;
  // Ascending limb: from (x0, 0) to the start of the shallow plateau (x1, y1).
  const double y0 = 0, y1 = 1 - dydx * (xs - x1);
  const double dydx01 = 1.25 * (y1 - y0) / (x1 - x0);
  const double x01 = x0 + 0.5 * (x1 - x0), y01 = y0 + 0.5 * (y1 - y0);
  // Shallow plateau: halfway between x1 and the shoulder.
  const double x1s = x1 + 0.5 * (xs - x1), y1s = y1 + 0.5 * (1 - y1);
  // Descending limb: from the top (1, 1) down to (x3, 0) through its midpoint.
  const double x23 = (x2 + delta) + 0.5 * (x3 - (x2 + delta)), y23 = 0.5;
  const double dydx23 = (0 - 1) / ((x3 - delta) - (x2 + delta));
  return SmoothCurve({CornerSegment(x0, ylow, 0, x01, y01, dydx01, c), CornerSegment(x01, y01, dydx01, x1s, y1s, dydx, c),
                      CornerSegment(x1s, y1s, dydx, x2, 1, 0, c), CornerSegment(x2, 1, 0, x23, y23, dydx23, c),
                      CornerSegment(x23, y23, dydx23, x3, ylow, 0, c)});
}

namespace {

std::vector<BezierSegment> ForceVelocitySegments(const ForceVelocityParameters& p) {
  const double fmax = p.max_eccentric_velocity_force_multiplier;
  if (!(fmax > 1)) throw std::invalid_argument("force-velocity: max_eccentric_velocity_force_multiplier must exceed 1");
  if (!(p.concentric_slope_at_vmax >= 0 && p.concentric_slope_at_vmax < 1 && p.concentric_slope_near_vmax > p.concentric_slope_at_vmax &&
        p.concentric_slope_near_vmax <= 1 && p.isometric_slope > 1 && p.eccentric_slope_at_vmax >= 0 &&
        p.eccentric_slope_at_vmax < fmax - 1 && p.eccentric_slope_near_vmax >= p.eccentric_slope_at_vmax &&
        p.eccentric_slope_near_vmax < fmax - 1))
    throw std::invalid_argument("force-velocity: slopes out of range");
  const double cC = ScaleCurviness(p.concentric_curviness), cE = ScaleCurviness(p.eccentric_curviness);
  const double xC = -1, yC = 0, xE = 1, yE = fmax;
  // Points near ±vmax where the slope has moved halfway between the two given ones.
  const double xNC = -0.9, yNC = yC + 0.5 * p.concentric_slope_near_vmax * (xNC - xC) + 0.5 * p.concentric_slope_at_vmax * (xNC - xC);
  const double xNE = 0.9, yNE = yE + 0.5 * p.eccentric_slope_near_vmax * (xNE - xE) + 0.5 * p.eccentric_slope_at_vmax * (xNE - xE);
  return {CornerSegment(xC, yC, p.concentric_slope_at_vmax, xNC, yNC, p.concentric_slope_near_vmax, cC),
          CornerSegment(xNC, yNC, p.concentric_slope_near_vmax, 0, 1, p.isometric_slope, cC),
          CornerSegment(0, 1, p.isometric_slope, xNE, yNE, p.eccentric_slope_near_vmax, cE),
          CornerSegment(xNE, yNE, p.eccentric_slope_near_vmax, xE, yE, p.eccentric_slope_at_vmax, cE)};
}

}  // namespace

SmoothCurve ForceVelocityCurve(const ForceVelocityParameters& p) { return SmoothCurve(ForceVelocitySegments(p)); }

SmoothCurve ForceVelocityInverseCurve(const ForceVelocityParameters& p) { return SmoothCurve(ForceVelocitySegments(p)).Inverse(); }

SmoothCurve FiberForceLengthCurve(const FiberForceLengthParameters& p) {
  const double e0 = p.strain_at_zero_force, eIso = p.strain_at_one_norm_force, kLow = p.stiffness_at_low_force, kIso = p.stiffness_at_one_norm_force;
  if (!(eIso > e0)) throw std::invalid_argument("fiber force-length: strain_at_one_norm_force must exceed strain_at_zero_force");
  if (!(kIso > 1 / (eIso - e0))) throw std::invalid_argument("fiber force-length: stiffness_at_one_norm_force too low");
  if (!(kLow > 0 && kLow < 1 / (eIso - e0))) throw std::invalid_argument("fiber force-length: stiffness_at_low_force out of range");
  const double c = ScaleCurviness(p.curviness);
  const double xZero = 1 + e0, xIso = 1 + eIso;
  // The toe: from zero force at xZero to the low-stiffness line a short way along.
  const double dx = std::min(0.1 * (1.0 / kIso), 0.1 * (xIso - xZero));
  const double xLow = xZero + dx, xFoot = xZero + 0.5 * (xLow - xZero), yLow = kLow * (xLow - xFoot);
  return SmoothCurve({CornerSegment(xZero, 0, 0, xLow, yLow, kLow, c), CornerSegment(xLow, yLow, kLow, xIso, 1, kIso, c)});
}

SmoothCurve TendonForceLengthCurve(const TendonForceLengthParameters& p) {
  const double eIso = p.strain_at_one_norm_force, kIso = p.stiffness_at_one_norm_force, fToe = p.norm_force_at_toe_end;
  if (!(eIso > 0)) throw std::invalid_argument("tendon force-length: strain_at_one_norm_force must be positive");
  if (!(fToe > 0 && fToe < 1)) throw std::invalid_argument("tendon force-length: norm_force_at_toe_end must lie in (0, 1)");
  if (!(kIso > 1 / eIso)) throw std::invalid_argument("tendon force-length: stiffness_at_one_norm_force must exceed 1/strain_at_one_norm_force");
  const double c = ScaleCurviness(p.curviness);
  const double xIso = 1 + eIso;
  const double xToe = (fToe - 1) / kIso + xIso;  // where the linear region begins
  // The toe's asymptote meets the x axis a tenth of the way to the toe (limits the curvature).
  const double xFoot = 1 + (xToe - 1) / 10;
  const double yToeMid = 0.5 * fToe, xToeMid = (yToeMid - 1) / kIso + xIso;
  const double dydxToeMid = yToeMid / (xToeMid - xFoot);
  const double xToeCtrl = xFoot + 0.5 * (xToeMid - xFoot), yToeCtrl = dydxToeMid * (xToeCtrl - xFoot);
  return SmoothCurve({CornerSegment(1, 0, 0, xToeCtrl, yToeCtrl, dydxToeMid, c), CornerSegment(xToeCtrl, yToeCtrl, dydxToeMid, xToe, fToe, kIso, c)});
}

ActiveForceLengthParameters ActiveForceLengthFrom(const PropertySet<ActiveForceLengthProperty>& v) {
  using K = ActiveForceLengthProperty;
  ActiveForceLengthParameters p;
  p.min_norm_active_fiber_length = v.get(K::kMinNormActiveFiberLength, p.min_norm_active_fiber_length);
  p.transition_norm_fiber_length = v.get(K::kTransitionNormFiberLength, p.transition_norm_fiber_length);
  p.max_norm_active_fiber_length = v.get(K::kMaxNormActiveFiberLength, p.max_norm_active_fiber_length);
  p.shallow_ascending_slope = v.get(K::kShallowAscendingSlope, p.shallow_ascending_slope);
  p.minimum_value = v.get(K::kMinimumValue, p.minimum_value);
  return p;
}

ForceVelocityParameters ForceVelocityFrom(const PropertySet<ForceVelocityProperty>& v) {
  using K = ForceVelocityProperty;
  ForceVelocityParameters p;
  p.concentric_slope_at_vmax = v.get(K::kConcentricSlopeAtVmax, p.concentric_slope_at_vmax);
  p.concentric_slope_near_vmax = v.get(K::kConcentricSlopeNearVmax, p.concentric_slope_near_vmax);
  p.isometric_slope = v.get(K::kIsometricSlope, p.isometric_slope);
  p.eccentric_slope_at_vmax = v.get(K::kEccentricSlopeAtVmax, p.eccentric_slope_at_vmax);
  p.eccentric_slope_near_vmax = v.get(K::kEccentricSlopeNearVmax, p.eccentric_slope_near_vmax);
  p.max_eccentric_velocity_force_multiplier = v.get(K::kMaxEccentricVelocityForceMultiplier, p.max_eccentric_velocity_force_multiplier);
  p.concentric_curviness = v.get(K::kConcentricCurviness, p.concentric_curviness);
  p.eccentric_curviness = v.get(K::kEccentricCurviness, p.eccentric_curviness);
  return p;
}

namespace {
// How many of `keys` the file set: OpenSim's optional curve properties are set all together
// or not at all (its ensureCurveUpToDate rejects a mixture).
template <class K>
int CountSet(const PropertySet<K>& v, std::initializer_list<K> keys, const char* curve, const char* names) {
  int n = 0;
  for (K k : keys) n += v.has(k) ? 1 : 0;
  if (n != 0 && n != static_cast<int>(keys.size()))
    throw std::invalid_argument(std::string(curve) + ": the optional properties " + names + " must all be set or all be left empty");
  return n;
}
}  // namespace

FiberForceLengthParameters FiberForceLengthFrom(const PropertySet<FiberForceLengthProperty>& v) {
  using K = FiberForceLengthProperty;
  FiberForceLengthParameters p;
  p.strain_at_zero_force = v.get(K::kStrainAtZeroForce, p.strain_at_zero_force);
  p.strain_at_one_norm_force = v.get(K::kStrainAtOneNormForce, p.strain_at_one_norm_force);
  // Left empty, OpenSim derives the stiffnesses and curviness from the strains: the slope
  // 2/(ε₁ − ε₀) at one normalised force, 0.2 at low force, curviness 0.75.
  if (CountSet(v, {K::kStiffnessAtLowForce, K::kStiffnessAtOneNormForce, K::kCurviness}, "FiberForceLengthCurve",
               "stiffness_at_low_force, stiffness_at_one_norm_force, curviness") == 0) {
    p.stiffness_at_one_norm_force = 2.0 / (p.strain_at_one_norm_force - p.strain_at_zero_force);
    p.stiffness_at_low_force = 0.2;
    p.curviness = 0.75;
    return p;
  }
  p.stiffness_at_low_force = *v[K::kStiffnessAtLowForce];
  p.stiffness_at_one_norm_force = *v[K::kStiffnessAtOneNormForce];
  p.curviness = *v[K::kCurviness];
  return p;
}

TendonForceLengthParameters TendonForceLengthFrom(const PropertySet<TendonForceLengthProperty>& v) {
  using K = TendonForceLengthProperty;
  TendonForceLengthParameters p;
  p.strain_at_one_norm_force = v.get(K::kStrainAtOneNormForce, p.strain_at_one_norm_force);
  // Left empty, OpenSim derives them from the strain: slope 1.375/ε₀ at one normalised force,
  // the toe ending at 2/3 of it, curviness 0.5.
  if (CountSet(v, {K::kStiffnessAtOneNormForce, K::kNormForceAtToeEnd, K::kCurviness}, "TendonForceLengthCurve",
               "stiffness_at_one_norm_force, norm_force_at_toe_end, curviness") == 0) {
    p.stiffness_at_one_norm_force = 1.375 / p.strain_at_one_norm_force;
    p.norm_force_at_toe_end = 2.0 / 3.0;
    p.curviness = 0.5;
    return p;
  }
  p.stiffness_at_one_norm_force = *v[K::kStiffnessAtOneNormForce];
  p.norm_force_at_toe_end = *v[K::kNormForceAtToeEnd];
  p.curviness = *v[K::kCurviness];
  return p;
}

}  // namespace msk
