#pragma once
/// @file
/// Reads OpenSim 4.x model files (.osim) into a msk::Model (docs/requirements.md §1).

#include <string>

#include "msk/model/model.hpp"

namespace msk {

/// Reads a model (OpenSim 3.x and 4.x documents). Joint types: CustomJoint, WeldJoint,
/// PinJoint, SliderJoint, UniversalJoint, GimbalJoint, BallJoint, FreeJoint, PlanarJoint.
/// Constraints: CoordinateCouplerConstraint. Forces: the muscles (Millard2012Equilibrium,
/// Thelen2003, RigidTendon, DeGrooteFregly2016, Schutte1993/Delp1990 _Deprecated), the
/// actuators (Coordinate, Point, Torque, Path), Ligament, CoordinateLimitForce, PathSpring,
/// PointToPointSpring, BushingForce. Curve objects whose properties take their defaults and
/// empty optional properties take OpenSim's defaults. Visual-only elements are ignored;
/// controllers, probes, contact geometry and contact forces are skipped with a note in
/// Model::warnings; any other element throws ParseError naming the element and its line.
Model ReadOsim(const std::string& path);
/// Parses the text of a model; `name` is used in error messages.
Model ParseOsim(const std::string& name, const std::string& content);

/// Appends the forces of an OpenSim ForceSet document (e.g. a reserve-actuator file, as an
/// AnalyzeTool's force_set_files) to `model`; their bodies and coordinates must exist in it.
/// With `replace`, the model's own forces (muscles, actuators, other forces) are dropped first
/// (AnalyzeTool's replace_force_set). Throws ParseError naming the file and line.
void AppendForceSet(Model& model, const std::string& path, bool replace = false);

}  // namespace msk
