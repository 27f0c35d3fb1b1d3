#pragma once
/// @file
/// The six axes of a CustomJoint as a function-based mobilizer can take them. Simbody's
/// MobilizedBody::FunctionBased asserts (an abort, not an exception) that the three rotation
/// axes, and the three translation axes, are pairwise more than 1e-5 from parallel
/// (|a × b| > 1e-5). An axis that never moves (a constant zero function) may be replaced by any
/// independent direction, as OpenSim does for CustomJoints whose unused axes are parallel; a
/// joint whose moving axes are (nearly) parallel is refused before Simbody sees it.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "msk/model/model.hpp"

namespace msk {

/// Whether three unit axes are independent the way Simbody requires: pairwise |a × b| > 1e-5,
/// and not coplanar (|det| > 1e-9).
bool AxesIndependent(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// The joint's axes (unit, as read) with unused ones replaced where needed so that each triple is
/// independent. Throws std::invalid_argument naming the joint when no replacement makes it so.
std::array<Eigen::Vector3d, 6> IndependentJointAxes(const Joint& joint);

/// The spatial transform of one of OpenSim's joint types other than CustomJoint, driven by
/// `coordinates` in the type's order (OpenSim's definitions: Pin about z, Slider along x,
/// Universal x then y, Gimbal and Ball body-fixed x-y-z, Free body-fixed x-y-z then translations
/// along the parent frame's x, y, z, Planar about z then along x and y; Weld none). Throws
/// std::invalid_argument when the number of coordinates is not the type's.
std::array<TransformAxis, 6> StandardJointAxes(JointType type, const std::vector<int>& coordinates);
/// Whether the joint's axes are StandardJointAxes(joint.type, joint.coordinates): a joint the
/// type's own element describes (otherwise only a CustomJoint does, e.g. after an edit).
bool HasStandardAxes(const Joint& joint);

}  // namespace msk
