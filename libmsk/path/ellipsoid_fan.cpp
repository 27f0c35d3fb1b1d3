#include "path/internal/ellipsoid_fan.hpp"

#include <cmath>

#include "path/internal/ellipsoid_nearest_lanes.hpp"
#include "path/internal/ellipsoid_nearest_point.hpp"

namespace msk::internal {
namespace {

constexpr int kFanSamples = 300;  // the chord split in 300; its interior points 1 … 298 are used

// The derivative K = ∂v/∂y of one fan blade v = (x − y)/|x − y|, x the surface point the
// blade's Newton iteration ended at (state s: x_k = a_k² y_k / P_k, P_k = t + a_k²). x is a root
// of g(t, y) = Σ a_k² y_k² / P_k² − 1 (the sextic over Π P_k²), so by the implicit function
// theorem ∂t/∂y_j = w_j / S with w_k = x_k / P_k and S = Σ x_k² / (a_k² P_k), and
//   ∂x/∂y − I = diag(d) − w wᵀ / S,   d_k = a_k² / P_k − 1,
//   K = (I − v vᵀ)/|x − y| · (∂x/∂y − I) = (diag(d) − v (d∘v)ᵀ − z wᵀ) / |x − y|,   z = (w − (v·w) v) / S.
// False where the iteration stopped off the surface (|g| ≥ 1e-6) or S vanishes. OpenSim stops it
// once the sextic is under 1e-9, which where the P_k are small (chord points deep inside, P_k
// ~ 0.07) leaves |g| at 1e-6 and more; the derivative of that stopped iterate is then not the
// root's (letting |g| up to 1e-4 through gave first-order errors of up to 0.7 % of the change),
// so such a fan keeps its full evaluation at the steps.
bool BladeRate(const GemsSextic& s, const Eigen::Vector3d& inv_a2, const Eigen::Vector3d& x, const Eigen::Vector3d& v, double nv,
               Eigen::Matrix3d& K) {
  const Eigen::Vector3d inv_P(1 / s.P, 1 / s.Q, 1 / s.R);
  const Eigen::Vector3d w = x.cwiseProduct(inv_P), xx = x.cwiseProduct(x).cwiseProduct(inv_a2);
  const double S = xx.dot(inv_P);
  if (!(std::abs(xx.sum() - 1) < 1e-6 && std::abs(S) > 1e-12)) return false;
  const Eigen::Vector3d d = s.a2.cwiseProduct(inv_P) - Eigen::Vector3d::Ones();
  const Eigen::Vector3d z = (w - v.dot(w) * v) / S, u = d.cwiseProduct(v);
  K.noalias() = -v * u.transpose();
  K.noalias() -= z * w.transpose();
  K.diagonal() += d;
  K /= nv;
  return true;
}

}  // namespace

// OpenSim's fan sum Σ v(i/300), i = 1 … 298, of the unit vectors v(τ) from the chord point
// r1 + τ·chord to its "nearest" surface point as OpenSim finds it (GemsNearestOnEllipsoid, whose
// Newton iteration ends at another root for some chord points: the sum has those blades too).
// Taken sample by sample: an integral of v over exact nearest points (our former rule) tilted the
// wrapping plane by up to 0.7 mrad from OpenSim's and left 6 moment arms more than 5 mm off. The
// samples' iterations run on SIMD lanes, each stopping at its own step as alone
// (path/internal/ellipsoid_nearest_lanes.hpp). With `rate`, also the sum's derivatives by r1
// and the chord (BladeRate).
EllipsoidFan OpenSimFan(const Eigen::Vector3d& semi, const Eigen::Vector3d& r1, const Eigen::Vector3d& chord, bool rate) {
  constexpr int kFirst = 1, kCount = kFanSamples - 2;  // samples 1 … 298
  // The samples' Newton iterations together on SIMD lanes, except those within OpenSim's 2e-13
  // of a coordinate plane (its planar case, one by one); then the blades summed in order.
  Eigen::Vector3d y[kCount], x[kCount];
  GemsSextic states[kCount];
  int state_of[kCount];
  int n = 0;
  for (int i = 0; i < kCount; ++i) {
    y[i] = r1 + (static_cast<double>(kFirst + i) / kFanSamples) * chord;
    state_of[i] = -1;
    if (GemsOnCoordinatePlane(y[i])) x[i] = GemsNearestOnEllipsoid(semi, y[i]);
    else states[n] = GemsSextic(semi, y[i]), state_of[i] = n++;
  }
  SolveGemsSextics(states, n);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d by_r1 = Eigen::Matrix3d::Zero(), by_chord = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d inv_a2 = semi.cwiseProduct(semi).cwiseInverse();
  bool valid = rate;
  for (int i = 0; i < kCount; ++i) {
    if (state_of[i] >= 0) x[i] = states[state_of[i]].Point(y[i]);
    Eigen::Vector3d v = x[i] - y[i];
    const double nv = v.norm();
    if (nv > 0) v /= nv;
    sum += v;
    if (!valid) continue;
    Eigen::Matrix3d K;
    // A blade from the planar special case, or of zero length, has no derivative here.
    valid = state_of[i] >= 0 && nv > 0 && BladeRate(states[state_of[i]], inv_a2, x[i], v, nv, K);
    if (!valid) continue;
    // y_i = r1 + τ_i chord: ∂y_i/∂r1 = I, ∂y_i/∂chord = τ_i I.
    by_r1 += K;
    by_chord += (static_cast<double>(kFirst + i) / kFanSamples) * K;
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
