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

/// Merges an OpenSim MarkerSet document (4.x socket_parent_frame or 3.x <body>) into `model` as
/// OpenSim's Model::updateMarkerSet does (a ScaleTool's marker_set_file): a marker of the same
/// name is replaced, and the file's markers come after the model's others, in file order.
/// Throws ParseError naming the file and line (an unknown body, a duplicate name, bad numbers).
void UpdateMarkerSet(Model& model, const std::string& path);
/// The model's markers as an OpenSim MarkerSet document (MarkerPlacer's output_marker_file).
std::string FormatMarkerSet(const Model& model);

/// The model as an OpenSim 4.x document (Version 40000) that OpenSim 4.6 loads and ReadOsim
/// reads back to the same model: bodies, joints (their own type's element where the axes are
/// still that type's, else a CustomJoint), coordinates, couplers, wrap objects, markers, muscles
/// with their paths, curves and properties, actuators and passive forces. Numbers are written in
/// their shortest exact form. A header comment names what the file does not hold: the elements
/// the reader skipped (Model::warnings), BushingForces (whose frames are not kept) and the
/// visual geometry.
std::string FormatOsim(const Model& model);
/// FormatOsim into `path`, atomically (io/atomic_file.hpp). Throws ParseError naming the path.
void WriteOsim(const Model& model, const std::string& path);

}  // namespace msk
