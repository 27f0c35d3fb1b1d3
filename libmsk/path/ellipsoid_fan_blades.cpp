// The fan's blades and their derivatives (path/internal/ellipsoid_fan_blades.hpp).
//
// The derivative K = ∂v/∂y of a blade v = (x − y)/|x − y|, x the surface point the blade's
// Newton iteration ended at (state s: x_k = a_k² y_k / P_k, P_k = t + a_k²). x is a root of
// g(t, y) = Σ a_k² y_k² / P_k² − 1 (the sextic over Π P_k²), so by the implicit function theorem
// ∂t/∂y_j = w_j / S with w_k = x_k / P_k and S = Σ x_k² / (a_k² P_k), and
//   ∂x/∂y − I = diag(d) − w wᵀ / S,   d_k = a_k² / P_k − 1,
//   K = (I − v vᵀ)/|x − y| · (∂x/∂y − I) = (diag(d) − v (d∘v)ᵀ − z wᵀ) / |x − y|,   z = (w − (v·w) v) / S.
// None where the iteration stopped off the surface (|g| ≥ 1e-6) or S vanishes. OpenSim stops it
// once the sextic is under 1e-9, which where the P_k are small (chord points deep inside, P_k
// ~ 0.07) leaves |g| at 1e-6 and more; the derivative of that stopped iterate is then not the
// root's (letting |g| up to 1e-4 through gave first-order errors of up to 0.7 % of the change),
// so such a fan keeps its full evaluation at the steps.

#include "path/internal/ellipsoid_fan_blades.hpp"

#include <cmath>

#include "path/internal/simd_lanes.hpp"

namespace msk::internal {

FanBlade FanBladeAlone(const GemsSextic& s, const Eigen::Vector3d& y, bool rate) {
  FanBlade b;
  const Eigen::Vector3d x = s.Point(y);
  b.v = x - y;
  const double nv = b.v.norm();
  if (nv > 0) b.v /= nv;
  b.has_rate = false;
  if (!rate || !(nv > 0)) return b;
  const Eigen::Vector3d& v = b.v;
  const Eigen::Vector3d inv_a2 = s.a2.cwiseInverse();
  const Eigen::Vector3d inv_P(1 / s.P, 1 / s.Q, 1 / s.R);
  const Eigen::Vector3d w = x.cwiseProduct(inv_P), xx = x.cwiseProduct(x).cwiseProduct(inv_a2);
  const double S = xx.dot(inv_P);
  if (!(std::abs(xx.sum() - 1) < 1e-6 && std::abs(S) > 1e-12)) return b;
  const Eigen::Vector3d d = s.a2.cwiseProduct(inv_P) - Eigen::Vector3d::Ones();
  const Eigen::Vector3d z = (w - v.dot(w) * v) / S, u = d.cwiseProduct(v);
  b.K.noalias() = -v * u.transpose();
  b.K.noalias() -= z * w.transpose();
  b.K.diagonal() += d;
  b.K /= nv;
  b.has_rate = true;
  return b;
}

namespace {

#if defined(MSK_SIMD_LANES)
// FanBladeAlone on four blades per vector: the same operations in the same order (products and
// sums left to right as Eigen's fixed-size reductions take them), divisions as divisions.
// Inlined into both compiled versions below.
__attribute__((always_inline)) inline void BladesOnLanes(const GemsSextic* states, const Eigen::Vector3d* y, int n, bool rate, FanBlade* out) {
  if (n <= 0) return;
  const Lanes zero = {};
  const Eigen::Vector3d& a2 = states[0].a2;
  const Lanes A0 = zero + a2[0], A1 = zero + a2[1], A2 = zero + a2[2];
  const Lanes I0 = zero + 1 / a2[0], I1 = zero + 1 / a2[1], I2 = zero + 1 / a2[2];
  const Lanes one = zero + 1.0, g_tol = zero + 1e-6, s_tol = zero + 1e-12;
  for (int base = 0; base < n; base += kLanes) {
    const int count = n - base < kLanes ? n - base : kLanes;
    Lanes y0, y1, y2, P, Q, R;
    for (int l = 0; l < kLanes; ++l) {
      const int k = base + (l < count ? l : 0);  // idle lanes repeat the first blade
      y0[l] = y[k][0], y1[l] = y[k][1], y2[l] = y[k][2];
      P[l] = states[k].P, Q[l] = states[k].Q, R[l] = states[k].R;
    }
    // GemsSextic::Point, then v = x − y and its norm.
    const Lanes x0 = A0 * y0 / P, x1 = A1 * y1 / Q, x2 = A2 * y2 / R;
    Lanes v0 = x0 - y0, v1 = x1 - y1, v2 = x2 - y2;
    const Lanes n2 = v0 * v0 + v1 * v1 + v2 * v2;
    Lanes nv;
    for (int l = 0; l < kLanes; ++l) nv[l] = std::sqrt(n2[l]);
    const Mask positive = (Mask)(nv > zero);
    v0 = (Lanes)(((Mask)(v0 / nv) & positive) | ((Mask)v0 & ~positive));
    v1 = (Lanes)(((Mask)(v1 / nv) & positive) | ((Mask)v1 & ~positive));
    v2 = (Lanes)(((Mask)(v2 / nv) & positive) | ((Mask)v2 & ~positive));
    for (int l = 0; l < count; ++l) {
      out[base + l].v = Eigen::Vector3d(v0[l], v1[l], v2[l]);
      out[base + l].has_rate = false;
    }
    if (!rate) continue;
    const Lanes ip0 = one / P, ip1 = one / Q, ip2 = one / R;
    const Lanes w0 = x0 * ip0, w1 = x1 * ip1, w2 = x2 * ip2;
    const Lanes xx0 = x0 * x0 * I0, xx1 = x1 * x1 * I1, xx2 = x2 * x2 * I2;
    const Lanes S = xx0 * ip0 + xx1 * ip1 + xx2 * ip2;
    const Lanes g = xx0 + xx1 + xx2 - one;
    const Mask ok = positive & (Mask)(g < g_tol) & (Mask)(g > -g_tol) & ((Mask)(S > s_tol) | (Mask)(S < -s_tol));
    const Lanes d[3] = {A0 * ip0 - one, A1 * ip1 - one, A2 * ip2 - one};
    const Lanes vw = v0 * w0 + v1 * w1 + v2 * w2;
    const Lanes v[3] = {v0, v1, v2}, w[3] = {w0, w1, w2};
    const Lanes z[3] = {(w0 - vw * v0) / S, (w1 - vw * v1) / S, (w2 - vw * v2) / S};
    const Lanes u[3] = {d[0] * v0, d[1] * v1, d[2] * v2};
    Lanes K[3][3];  // K[row][column]
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        Lanes k = -(v[i] * u[j]) - z[i] * w[j];
        if (i == j) k += d[i];
        K[i][j] = k / nv;
      }
    for (int l = 0; l < count; ++l) {
      FanBlade& b = out[base + l];
      b.has_rate = ok[l] != 0;
      if (!b.has_rate) continue;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) b.K(i, j) = K[i][j][l];
    }
  }
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void BladesAvx2(const GemsSextic* states, const Eigen::Vector3d* y, int n, bool rate, FanBlade* out) {
  BladesOnLanes(states, y, n, rate, out);
}
#endif
void BladesBaseline(const GemsSextic* states, const Eigen::Vector3d* y, int n, bool rate, FanBlade* out) { BladesOnLanes(states, y, n, rate, out); }
#endif

}  // namespace

void CalcFanBlades(const GemsSextic* states, const Eigen::Vector3d* y, int n, bool rate, FanBlade* out, LaneInstructions instructions) {
#if defined(MSK_SIMD_LANES)
#if defined(__x86_64__)
  if (UseAvx2(instructions)) return BladesAvx2(states, y, n, rate, out);
#endif
  BladesBaseline(states, y, n, rate, out);
#else
  (void)instructions;
  for (int k = 0; k < n; ++k) out[k] = FanBladeAlone(states[k], y[k], rate);
#endif
}

}  // namespace msk::internal
