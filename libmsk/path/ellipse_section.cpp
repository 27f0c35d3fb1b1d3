#include "path/internal/ellipse_section.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

namespace msk::internal {
namespace {

// 12-point Gauss–Legendre nodes and weights on [−1, 1] (positive half; symmetric): the
// section arcs are smooth, and 12 points give their length to ~1e-10 relative.
const double kGlX[6] = {0.1252334085114689, 0.3678314989981802, 0.5873179542866175, 0.7699026741943047, 0.9041172563704749, 0.9815606342467192};
const double kGlW[6] = {0.2491470458134028, 0.2334925365383548, 0.2031674267230659, 0.1600783285433462, 0.1069393259953184, 0.0471753363865118};

}  // namespace

PlanePath AroundSection(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& D, const Eigen::Vector3d& u,
                        const Eigen::Vector3d& w) {
  PlanePath out;
  const double L12 = (p2 - p1).norm();
  // Section conic in plane coordinates (s along u, t along w from p1): Xᵀ M X + 2 gᵀ X + h = 0.
  Eigen::Matrix2d M;
  M << u.dot(D.cwiseProduct(u)), u.dot(D.cwiseProduct(w)), w.dot(D.cwiseProduct(u)), w.dot(D.cwiseProduct(w));
  const Eigen::Vector2d g(u.dot(D.cwiseProduct(p1)), w.dot(D.cwiseProduct(p1)));
  const double h = p1.dot(D.cwiseProduct(p1)) - 1;
  const Eigen::Vector2d c = -M.ldlt().solve(g);
  const double k = c.dot(M * c) - h;
  if (!(k > 0)) return out;
  // Principal axes of the symmetric 2x2 M in closed form: eigenvalues m ± r, the first
  // eigenvector at angle ψ with tan 2ψ = 2 M01 / (M00 − M11).
  const double mean = 0.5 * (M(0, 0) + M(1, 1)), half_diff = 0.5 * (M(0, 0) - M(1, 1));
  const double r = std::hypot(half_diff, M(0, 1));
  const double psi = 0.5 * std::atan2(M(0, 1), half_diff);
  Eigen::Matrix2d V;
  V << std::cos(psi), -std::sin(psi), std::sin(psi), std::cos(psi);
  const double lam0 = mean + r, lam1 = mean - r;
  if (!(lam1 > 0)) return out;
  const Eigen::Vector2d axes(std::sqrt(k / lam0), std::sqrt(k / lam1));
  auto point = [&](double th) { return Eigen::Vector2d(c + V * Eigen::Vector2d(axes[0] * std::cos(th), axes[1] * std::sin(th))); };
  // Tangents in the ellipse's unit-circle coordinates (the affine map keeps tangency).
  auto circle = [&](const Eigen::Vector2d& P) { return Eigen::Vector2d((V.transpose() * (P - c)).cwiseQuotient(axes)); };
  const Eigen::Vector2d A = circle(Eigen::Vector2d(0, 0)), B = circle(Eigen::Vector2d(L12, 0));
  if (A.norm() <= 1 || B.norm() <= 1) return out;
  const double pa = std::atan2(A.y(), A.x()), ga = std::acos(1 / A.norm()), pb = std::atan2(B.y(), B.x()), gb = std::acos(1 / B.norm());
  for (int dir : {+1, -1}) {
    const double t1 = pa + dir * ga, t2 = pb - dir * gb;
    const double span = Wrap2Pi(dir * (t2 - t1));
    const double mid_th = t1 + dir * span / 2;
    const Eigen::Vector2d m = point(mid_th);
    if (!(m.y() > 0)) continue;  // the side of w
    // Arc length ∫ |X'(θ)| dθ over the span, by Gauss–Legendre; V is a rotation, so
    // |X'(θ)|² = a² sin²θ + b² cos²θ, and θ = θ_mid ± δ_i by the angle-addition formulas.
    double arc = 0;
    const double sm = std::sin(mid_th), cm = std::cos(mid_th), a2 = axes[0] * axes[0], b2 = axes[1] * axes[1];
    for (int i = 0; i < 6; ++i) {
      const double dl = kGlX[i] * span / 2, sd = std::sin(dl), cd = std::cos(dl);
      for (const double sgn : {-1.0, 1.0}) {
        const double st = sm * cd + sgn * cm * sd, ct = cm * cd - sgn * sm * sd;
        arc += kGlW[i] * std::sqrt(a2 * st * st + b2 * ct * ct);
      }
    }
    arc *= span / 2;
    const Eigen::Vector2d T1 = point(t1), T2 = point(t2);
    const double len = T1.norm() + arc + (Eigen::Vector2d(L12, 0) - T2).norm();
    if (len < out.length) {
      out.length = len;
      out.arc = arc;
      out.r1 = p1 + T1.x() * u + T1.y() * w;
      out.r2 = p1 + T2.x() * u + T2.y() * w;
      out.mid = p1 + m.x() * u + m.y() * w;
      out.valid = true;
    }
  }
  return out;
}

}  // namespace msk::internal
