#include "path/internal/opensim_torus_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msk::internal {
namespace {

/// OpenSim's residual along the line x(u) = p + u·n: d/du of |x|² − 4·r·ρ(x), ρ the distance
/// from the torus axis (its factor 2 on the radius term makes this the stationarity condition
/// of the distance to a circle of radius 2r). Evaluated term by term in OpenSim's order: the
/// search differentiates it by forward differences with steps of 1.5e-8·|u|, which turn a
/// last-bit difference in the residual into a different path to the same root and a stop a few
/// nanometres away, enough to put the long tube wraps micrometres off (ECRL about flexion).
double Residual(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double r, double u) {
  const double c2 = 2.0 * (p.x() * n.x() + p.y() * n.y() + p.z() * n.z());
  const double c3 = p.x() * n.x() + p.y() * n.y();
  const double c4 = n.x() * n.x() + n.y() * n.y();
  const double c5 = p.x() * p.x() + p.y() * p.y();
  return c2 + 2.0 * u - 2.0 * r * (2.0 * c4 * u + 2.0 * c3) / std::sqrt(u * u * c4 + 2.0 * c3 * u + c5);
}

/// MINPACK's lmpar for one unknown: the step x minimising |R x − qtb|² + par·|d x|² with |d x|
/// within 10 % of δ (Gauss–Newton, par = 0, when that step is already inside 1.1 δ). R and qtb
/// are the QR factor and rotated residual of lmdif (R = −J, qtb = −f); the damped system is
/// solved by qrsolv's Givens rotation, and par updated by Moré's Newton step on the secular
/// equation, which for one unknown lands on the boundary in a single step. `par` carries over.
double LevenbergStep(double R, double qtb, double d, double delta, double& par) {
  constexpr double kDwarf = std::numeric_limits<double>::min();
  double x = qtb / R;
  double dx = d * x, dxnorm = std::abs(dx), fp = dxnorm - delta;
  if (fp <= 0.1 * delta) {
    par = 0;
    return x;
  }
  double temp = std::abs((d * (dx / dxnorm)) / R);
  double parl = ((fp / delta) / temp) / temp;
  const double gnorm = std::abs((R * qtb) / d);
  double paru = gnorm / delta;
  if (paru == 0) paru = kDwarf / std::min(delta, 0.1);
  par = std::min(std::max(par, parl), paru);
  if (par == 0) par = gnorm / dxnorm;
  for (int iter = 1;; ++iter) {
    if (par == 0) par = std::max(kDwarf, 0.001 * paru);
    // qrsolv: one Givens rotation folds √par·d into R.
    const double s = std::sqrt(par) * d;
    double sdiag = R, w = qtb;
    if (s != 0) {
      double sn, cs;
      if (std::abs(R) < std::abs(s)) {
        const double cot = R / s;
        sn = 0.5 / std::sqrt(0.25 + 0.25 * cot * cot);
        cs = sn * cot;
      } else {
        const double tn = s / R;
        cs = 0.5 / std::sqrt(0.25 + 0.25 * tn * tn);
        sn = cs * tn;
      }
      sdiag = cs * R + sn * s;
      w = cs * qtb;
    }
    x = sdiag != 0 ? w / sdiag : 0.0;
    dx = d * x;
    dxnorm = std::abs(dx);
    temp = fp;
    fp = dxnorm - delta;
    if (std::abs(fp) <= 0.1 * delta || (parl == 0 && fp <= temp && temp < 0) || iter == 10) break;
    temp = std::abs((d * (dx / dxnorm)) / sdiag);
    const double parc = ((fp / delta) / temp) / temp;
    if (fp > 0) parl = std::max(parl, par);
    if (fp < 0) paru = std::min(paru, par);
    par = std::max(parl, par + parc);
  }
  return x;
}


// Moré's trust-region Levenberg–Marquardt (MINPACK lmdif, mode 1) in one unknown u, started at
// 0, each operation in MINPACK's order: its stopping point (xtol = 1e-4) depends on the path,
// and the path on the last bits. With `minpack_jacobian`, MINPACK's own (the Jacobian by
// fdjac2's relative step √ε·|u|, its calls counted towards the 500); otherwise the variant OpenSim
// 4.6 links (Common/Lmdif: a constant step of 1e-5 and only the trial points counted), whose stop can lie
// tens of micrometres along the line from MINPACK's (ECRL at flexion step 194 of the sweep: the
// tube's circle point 0.0728 rad round, where MINPACK's search stops at 0.0742).
template <class F>
double LmdifSearch(const F& f, bool minpack_jacobian) {
  constexpr double kFactor = 0.2, kFtol = 1e-4, kXtol = 1e-4;
  constexpr int kMaxCalls = 500;
  const double eps = std::sqrt(std::numeric_limits<double>::epsilon());
  double u = 0, r = f(u), fnorm = std::abs(r);
  int calls = 1;
  double par = 0, diag = 0, delta = 0, xnorm = 0;
  for (int iter = 1;; ) {
    if (!std::isfinite(r) || fnorm == 0) break;
    // Forward-difference derivative.
    const double h = minpack_jacobian ? (u != 0 ? eps * std::abs(u) : eps) : 1e-5;
    const double J = (f(u + h) - r) / h;
    if (minpack_jacobian) ++calls;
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
      const double p = -LevenbergStep(-J, -r, diag, delta, par);
      const double pnorm = std::abs(diag * p);
      if (iter == 1) delta = std::min(delta, pnorm);
      const double r1 = f(u + p);
      ++calls;
      const double fnorm1 = std::abs(r1);
      const double actred = 0.1 * fnorm1 < fnorm ? 1 - (fnorm1 / fnorm) * (fnorm1 / fnorm) : -1.0;
      const double t1 = std::abs(-J * p) / fnorm, t2 = std::sqrt(par) * pnorm / fnorm;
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
  return u;
}

/// The unit direction from `from` to `to` as OpenSim forms it: each component divided by the norm.
Eigen::Vector3d Direction(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  const double mag = std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
  return Eigen::Vector3d(d.x() / mag, d.y() / mag, d.z() / mag);
}

Eigen::Vector3d SearchPoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double circle_radius, bool minpack_jacobian) {
  const Eigen::Vector3d n = Direction(from, to);
  const double u = LmdifSearch([&](double v) { return Residual(from, n, circle_radius, v); }, minpack_jacobian);
  return from + u * n;
}

}  // namespace

Eigen::Vector3d OpenSimTorusSearchPoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double circle_radius) {
  return SearchPoint(from, to, circle_radius, false);
}

Eigen::Vector3d MinpackTorusSearchPoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double circle_radius) {
  return SearchPoint(from, to, circle_radius, true);
}

}  // namespace msk::internal
