#include "path/internal/ellipsoid_fan.hpp"

#include <cmath>

#include "path/internal/ellipsoid_fan_blades.hpp"
#include "path/internal/ellipsoid_nearest_lanes.hpp"
#include "path/internal/ellipsoid_nearest_point.hpp"

namespace msk::internal {
namespace {

constexpr int kFanSamples = 300;  // the chord split in 300; its interior points 1 … 298 are used
constexpr int kFirst = 1, kCount = kFanSamples - 2;  // samples 1 … 298

// τ_i = (1 + i)/300, the samples' places along the chord, divided at compile time (correctly
// rounded, as at run time) rather than twice per sample.
struct Places {
  double tau[kCount] = {};
  constexpr Places() {
    for (int i = 0; i < kCount; ++i) tau[i] = static_cast<double>(kFirst + i) / kFanSamples;
  }
};
constexpr Places kPlaces;

}  // namespace

// OpenSim's fan sum Σ v(i/300), i = 1 … 298, of the unit vectors v(τ) from the chord point
// r1 + τ·chord to its "nearest" surface point as OpenSim finds it (GemsNearestOnEllipsoid, whose
// Newton iteration ends at another root for some chord points: the sum has those blades too).
// Taken sample by sample: an integral of v over exact nearest points (our former rule) tilted the
// wrapping plane by up to 0.7 mrad from OpenSim's and left 6 moment arms more than 5 mm off. The
// samples' iterations run on SIMD lanes, each stopping at its own step as alone
// (path/internal/ellipsoid_nearest_lanes.hpp). With `rate`, also the sum's derivatives by r1
// and the chord (the blades', path/ellipsoid_fan_blades.cpp).
EllipsoidFan OpenSimFan(const Eigen::Vector3d& semi, const Eigen::Vector3d& r1, const Eigen::Vector3d& chord, bool rate) {
  // The samples' Newton iterations together on SIMD lanes, except those within OpenSim's 2e-13
  // of a coordinate plane (its planar case, one by one); then their blades, also on lanes, and
  // the blades summed in order.
  Eigen::Vector3d y[kCount], lane_y[kCount];
  GemsSextic states[kCount];
  FanBlade blades[kCount];
  int state_of[kCount];
  int n = 0;
  for (int i = 0; i < kCount; ++i) {
    y[i] = r1 + kPlaces.tau[i] * chord;
    state_of[i] = -1;
    if (!GemsOnCoordinatePlane(y[i])) states[n] = GemsSextic(semi, y[i]), lane_y[n] = y[i], state_of[i] = n++;
  }
  SolveGemsSextics(states, n);
  CalcFanBlades(states, lane_y, n, rate, blades);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d by_r1 = Eigen::Matrix3d::Zero(), by_chord = Eigen::Matrix3d::Zero();
  bool valid = rate;
  for (int i = 0; i < kCount; ++i) {
    const FanBlade* blade = state_of[i] >= 0 ? &blades[state_of[i]] : nullptr;
    Eigen::Vector3d v;
    if (blade) {
      v = blade->v;
    } else {
      v = GemsNearestOnEllipsoid(semi, y[i]) - y[i];
      const double nv = v.norm();
      if (nv > 0) v /= nv;
    }
    sum += v;
    // A blade from the planar special case, or without a derivative, ends the derivative's sum.
    valid = valid && blade && blade->has_rate;
    if (!valid) continue;
    // y_i = r1 + τ_i chord: ∂y_i/∂r1 = I, ∂y_i/∂chord = τ_i I.
    by_r1 += blade->K;
    by_chord += kPlaces.tau[i] * blade->K;
  }
  EllipsoidFan fan;
  fan.x1 = r1;
  fan.chord = chord;
  fan.sum = sum;
  if (rate) {
    fan.jacobian << by_r1, by_chord;
    fan.valid = valid && fan.jacobian.allFinite();
  }
  return fan;
}

Eigen::Vector3d FanNear(const EllipsoidFan& fan, const Eigen::Vector3d& r1, const Eigen::Vector3d& chord) {
  Eigen::Matrix<double, 6, 1> d;
  d << r1 - fan.x1, chord - fan.chord;
  return fan.sum + fan.jacobian * d;
}

}  // namespace msk::internal
