#include "path/internal/opensim_torus_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msk::internal {
namespace {

/// OpenSim's residual along the line x(u) = p + u·n: d/du of |x|² − 4·r·ρ(x), ρ the distance
/// from the torus axis (its factor 2 on the radius term makes this the stationarity condition
/// of the distance to a circle of radius 2r).
double Residual(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double r, double u) {
  const double c3 = p.x() * n.x() + p.y() * n.y();
  const double c4 = n.x() * n.x() + n.y() * n.y();
  const double c5 = p.x() * p.x() + p.y() * p.y();
  const double rho = std::sqrt(u * u * c4 + 2 * c3 * u + c5);
  return 2 * p.dot(n) + 2 * u - 4 * r * (c4 * u + c3) / rho;
}

}  // namespace

Eigen::Vector3d OpenSimTorusSearchPoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double circle_radius) {
  // Moré's trust-region Levenberg–Marquardt (MINPACK lmdif, mode 1) in one unknown, where the
  // Levenberg parameter that puts a step on the trust-region boundary is known in closed form.
  constexpr double kFactor = 0.2, kFtol = 1e-4, kXtol = 1e-4;
  constexpr int kMaxCalls = 500;
  const double eps = std::sqrt(std::numeric_limits<double>::epsilon());
  const Eigen::Vector3d n = (to - from).normalized();
  auto f = [&](double u) { return Residual(from, n, circle_radius, u); };

  double u = 0, r = f(u), fnorm = std::abs(r);
  int calls = 1;
  double par = 0, diag = 0, delta = 0, xnorm = 0;
  for (int iter = 1;; ) {
    if (!std::isfinite(r) || fnorm == 0) break;
    // Forward-difference derivative, as lmdif's fdjac2 takes it.
    const double h = u != 0 ? eps * std::abs(u) : eps;
    const double J = (f(u + h) - r) / h;
    ++calls;
    if (!std::isfinite(J) || J == 0) break;
    if (iter == 1) {
      diag = std::abs(J);
      xnorm = diag * std::abs(u);
      delta = kFactor * xnorm;
      if (delta == 0) delta = kFactor;
    }
    diag = std::max(diag, std::abs(J));
    bool done = false;
    for (;;) {
      // The step: Gauss–Newton if it lies within 1.1 δ, else on the boundary (lmpar keeps the
      // previous parameter when that already gives a step within 10 % of δ).
      const double gn = -r / J, gn_norm = diag * std::abs(gn);
      double p;
      if (gn_norm <= 1.1 * delta) {
        par = 0;
        p = gn;
      } else {
        const double parl = (gn_norm - delta) / delta * J * J / (diag * diag);  // |D·p| = δ exactly
        const double paru = std::abs(J * r) / diag / delta;
        par = std::min(std::max(par, parl), paru);
        if (diag * std::abs(J * r) / (J * J + par * diag * diag) < 0.9 * delta) par = parl;
        p = -J * r / (J * J + par * diag * diag);
      }
      const double pnorm = diag * std::abs(p);
      if (iter == 1) delta = std::min(delta, pnorm);
      const double r1 = f(u + p);
      ++calls;
      const double fnorm1 = std::abs(r1);
      const double actred = 0.1 * fnorm1 < fnorm ? 1 - (fnorm1 / fnorm) * (fnorm1 / fnorm) : -1.0;
      const double t1 = std::abs(J * p) / fnorm, t2 = std::sqrt(par) * pnorm / fnorm;
      const double prered = t1 * t1 + t2 * t2 / 0.5, dirder = -(t1 * t1 + t2 * t2);
      const double ratio = prered != 0 ? actred / prered : 0;
      if (ratio <= 0.25) {
        double temp = actred >= 0 ? 0.5 : 0.5 * dirder / (dirder + 0.5 * actred);
        if (0.1 * fnorm1 >= fnorm || temp < 0.1) temp = 0.1;
        delta = temp * std::min(delta, pnorm / 0.1);
        par /= temp;
      } else if (par == 0 || ratio >= 0.75) {
        delta = pnorm / 0.5;
        par *= 0.5;
      }
      if (ratio >= 1e-4 && std::isfinite(r1)) {
        u += p;
        r = r1;
        fnorm = fnorm1;
        xnorm = diag * std::abs(u);
        ++iter;
      }
      if ((std::abs(actred) <= kFtol && prered <= kFtol && 0.5 * ratio <= 1) || delta <= kXtol * xnorm || calls >= kMaxCalls) done = true;
      if (done || ratio >= 1e-4) break;
    }
    if (done) break;
  }
  return from + u * n;
}

}  // namespace msk::internal
