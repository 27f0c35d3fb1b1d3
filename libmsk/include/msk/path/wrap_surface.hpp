#pragma once
/// @file
/// Wrapping one straight path segment over one surface, in the surface's own frame (docs/requirements.md §2):
/// the shortest path from p1 to p2 that does not pass through the surface, as tangent lines
/// and a geodesic on the surface — great circles on a sphere, helices on a cylinder, and on an
/// ellipsoid the shortest of the plane-section paths through p1 and p2 (Garner & Pandy 2000,
/// the obstacle-set method). A quadrant ("+y", "-x", …) restricts the side a wrap may take; as
/// in OpenSim a constrained cylinder wraps whenever the straight segment passes on the wrong
/// side, an unconstrained surface (and any ellipsoid) only when the segment cuts it.

#include <Eigen/Core>

#include "msk/model/muscle_description.hpp"

namespace msk {

enum class WrapStatus { kNoWrap, kInside, kWrapped, kMandatory };

struct WrapSolution {
  WrapStatus status = WrapStatus::kNoWrap;
  Eigen::Vector3d r1{0, 0, 0}, r2{0, 0, 0};  ///< tangent points, in the surface frame
  double surface_length = 0;                 ///< along the surface from r1 to r2
};

WrapSolution WrapOverSphere(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double radius, int axis, int sign);
WrapSolution WrapOverCylinder(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double radius, double length, int axis, int sign);
/// A search hint carried from one evaluation to the next (the ellipsoid's plane angle): with
/// `local` set only the neighbourhood of the last solution is searched (for the small steps of
/// moment-arm differences), else the whole circle, and the result is stored back.
struct WrapHint {
  double phi = 0;
  bool valid = false;
};

WrapSolution WrapOverEllipsoid(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& semi_axes, int axis, int sign,
                               WrapHint* hint = nullptr, bool local = false);
WrapSolution WrapOverTorus(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double inner_radius, double outer_radius, int axis, int sign,
                           bool single_wrap = false, PathConvention convention = PathConvention::kOpenSim);

/// A cylinder wrap as OpenSim 4.6 places it (tangent points slid onto the apex plane, the long
/// way round by its own rule, and with `adjust_tangency` — OpenSim does it only when the path has
/// more than one wrap — the tangent points slid towards tangency by its 0.1° rule): the length
/// users compare with.
WrapSolution WrapOverCylinderAsOpenSim(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double radius, double length, int axis, int sign,
                                       bool adjust_tangency);

/// OpenSim's ellipsoid fan (WrapOverEllipsoidAsOpenSim: the sum of 298 blades, each the unit
/// vector from a chord point to the surface point its Newton iteration ends at) to first order,
/// so that a moment arm's steps, which move the chord by micrometres, need not repeat those
/// iterations: the chord it was taken over (entry point x1 and chord vector, in OpenSim's
/// normalized coordinates), the sum, and the sum's derivatives by x1 (columns 0–2) and by the
/// chord (3–5). `valid`: every blade ended on a root of the nearest-point condition, where the
/// implicit-function derivative holds.
struct EllipsoidFan {
  Eigen::Vector3d x1{0, 0, 0}, chord{0, 0, 0}, sum{0, 0, 0};
  Eigen::Matrix<double, 3, 6> jacobian = Eigen::Matrix<double, 3, 6>::Zero();
  bool valid = false;
};

/// An ellipsoid wrap as OpenSim 4.6 places it: round the section by the plane through p1, p2
/// and the surface point its "hybrid" rule picks from the chord p1p2 cuts through the ellipsoid
/// (not the shortest plane), measured along the arc OpenSim measures. Where OpenSim's measure is
/// undefined (it returns NaN) the surface length is NaN, or with `undefined_as_shortest` the
/// shortest wrap (WrapOverEllipsoid) is returned instead.
/// `record`, if given, receives the fan's first-order form (valid only if the fan was taken);
/// `about`, if given and taken over a chord within 1e-4 (normalized) of this one's, stands in
/// for the fan (a moment arm's step about the pose `about` was recorded at).
WrapSolution WrapOverEllipsoidAsOpenSim(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& semi_axes, int axis, int sign,
                                        bool undefined_as_shortest = false, const EllipsoidFan* about = nullptr, EllipsoidFan* record = nullptr);

/// Dispatch on the object's shape (points in the object's frame). `single_wrap`: the path has
/// no other wrap (OpenSim then skips the cylinder's tangency iterations). `undefined_as_shortest`:
/// see WrapOverEllipsoidAsOpenSim, as are `about` and `record` (used by ellipsoids under
/// OpenSim's conventions only).
WrapSolution WrapOver(const WrapObject& object, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, WrapHint* hint = nullptr, bool local = false,
                      bool single_wrap = false, PathConvention convention = PathConvention::kOpenSim, bool undefined_as_shortest = false,
                      const EllipsoidFan* about = nullptr, EllipsoidFan* record = nullptr);

}  // namespace msk
