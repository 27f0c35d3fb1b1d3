#pragma once
// A path that goes round an ellipsoid inside one plane: the ellipse the plane cuts from the
// ellipsoid, the tangent points on it seen from the two ends, and the arc between them: what the
// shortest ellipsoid wrap searches over the plane's rotation about the segment.

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace msk::internal {

inline double Wrap2Pi(double a) {
  constexpr double kTwoPi = 2 * M_PI;
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

struct PlanePath {
  double length = std::numeric_limits<double>::infinity();  ///< tangent line + arc + tangent line
  double arc = 0;                                            ///< the arc on the chosen side
  Eigen::Vector3d r1, r2, mid;                               ///< tangent points, the arc's midpoint
  bool valid = false;
};

/// The shortest path from p1 to p2 around the ellipse cut from the ellipsoid (D = diag(1/a²…))
/// by the plane through p1 and p2 that contains the unit direction u = (p2 − p1)/|p2 − p1| and
/// the side direction w (unit, ⊥ u), going round on w's side. Invalid when the plane misses
/// the ellipsoid or an end lies inside the section.
PlanePath AroundSection(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& D, const Eigen::Vector3d& u,
                        const Eigen::Vector3d& w);

}  // namespace msk::internal
