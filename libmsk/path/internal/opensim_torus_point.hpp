#pragma once
// Where OpenSim 4.6's WrapTorus puts the tube it wraps over: the point of the line p1p2 its
// search for "the closest point to the centre circle" ends at. Reproduced for the lengths users
// compare with; PathConvention::kShortest uses the true closest point instead.

#include <Eigen/Core>

namespace msk::internal {

/// The point `from + u·n` (n the unit direction towards `to`) at which OpenSim's
/// Levenberg–Marquardt search, started at u = 0, stops. Its residual is the derivative of the
/// squared distance to the centre circle with the radius term doubled: it seeks the stationary
/// points of the distance to a circle of radius 2·`circle_radius` (minimum or maximum), not the
/// closest point to the circle itself. The search is the MINPACK `lmdif` trust-region method in
/// one unknown with OpenSim's settings (step factor 0.2, ftol = xtol = 1e-4, 500 calls) as
/// OpenSim 4.6 links it: its Jacobian by a constant forward step of 1e-5, and only the trial
/// points counted towards the 500.
Eigen::Vector3d OpenSimTorusSearchPoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double circle_radius);

/// The same search with MINPACK's own lmdif (fdjac2's relative step √ε·|u|, every call
/// counted): the reference the search's arithmetic is checked against (SciPy's leastsq).
Eigen::Vector3d MinpackTorusSearchPoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double circle_radius);

}  // namespace msk::internal
