#pragma once
// OpenSim's cylinder wrap (and the torus's tube, which is one) on a path with other wraps, split
// at its tangency slide (opensim_cylinder_wrap.cpp): placed, the wrap's status, side and turn
// are known; the slide then only moves the two tangent points along their surface lines, up to
// 100 iterations — most of the wrap's cost, and on MoBL-ARMS's forearm tori mostly spent on
// segments that do not get the wrap (docs/moment_arms.md, "Which segment gets the wrap").
// Because the slide keeps each tangent point's horizontal distance from its end point and the
// helix's turn, those bound the length the finished wrap adds from below, before the slide; a
// torus's segment is bounded before its tube is placed too (TubeAddedPathAtLeast).

#include <Eigen/Core>

#include "msk/model/muscle_description.hpp"
#include "msk/path/wrap_surface.hpp"

namespace msk::internal {

/// No default values: WrapPath keeps a few dozen of these on its stack per evaluation, written
/// only as used. Unwrapped() is the complete unwrapped state, where every placement starts.
struct PendingSlide {
  /// The finished wrap's status (the slide does not change it); kWrapped or kMandatory for a
  /// wrap that has a slide to finish, else the finished wrap is WrapSolution{status}.
  WrapStatus status;
  Eigen::Vector3d p1, p2;  ///< the segment's ends, in the cylinder's frame
  Eigen::Vector3d r1, r2;  ///< tangent points placed, before the slide
  double radius, turn;
  bool adjust_tangency;  ///< slide (OpenSim: the path has more than one wrap)
  /// A torus's tube (status kWrapped, a torus competing on the length it adds): the cylinder's
  /// frame from the torus's, p_cyl = R (p − c); the finished wrap is in the torus's frame.
  bool tube;
  Eigen::Matrix3d R;
  Eigen::Vector3d c;
};

inline PendingSlide Unwrapped() {
  PendingSlide s;
  s.status = WrapStatus::kNoWrap;
  s.radius = s.turn = 0;
  s.adjust_tangency = s.tube = false;
  s.p1.setZero();
  s.p2.setZero();
  s.r1.setZero();
  s.r2.setZero();
  s.R.setIdentity();
  s.c.setZero();
  return s;
}

/// WrapOverCylinderAsOpenSim up to its slide.
PendingSlide PlaceCylinderAsOpenSim(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double radius, double length, int axis, int sign,
                                    bool adjust_tangency);

/// WrapOverTorus under OpenSim's conventions up to its tube's slide.
PendingSlide PlaceTorusAsOpenSim(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double inner_radius, double outer_radius, int axis, int sign,
                                 bool single_wrap);

/// The wrap finished exactly as WrapOverCylinderAsOpenSim / WrapOverTorus finish it (the same
/// operations in the same order: bit-identical).
WrapSolution FinishSlide(const PendingSlide& pending);

/// A lower bound on |r1 − p1| + surface length + |p2 − r2| of the finished wrap: the two
/// horizontal distances (in the cylinder's frame, kept by the slide) plus R·|turn| (the helix
/// √((R·turn)² + Δz²) is no shorter). Exact arithmetic; callers allow for rounding.
double AddedPathAtLeast(const PendingSlide& pending);

/// A lower bound on |r1 − p1| + surface length + |p2 − r2| of a torus's wrap before its tube is
/// placed: the tube's axis is a tangent of the centre circle (radius `outer`, z = 0), at least
/// √(p_z² + max(0, outer − ρ_p)²) from an end point p, and each tangent point is at least
/// √(d² − inner²) from its end point for the axis distance d (the slide moves neither).
double TubeAddedPathAtLeast(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double inner_radius, double outer_radius);

/// Whether `object` under `convention` has a slide to defer, and if so its placement for the
/// segment p1p2 (surface frame), on a path with other wraps (OpenSim slides only there):
/// OpenSim's cylinders and tori.
bool PlaceWithPendingSlide(const WrapObject& object, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, PathConvention convention,
                           PendingSlide& pending);

}  // namespace msk::internal
