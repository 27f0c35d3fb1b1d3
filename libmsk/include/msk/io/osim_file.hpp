#pragma once
/// @file
/// Reads OpenSim 4.x model files (.osim) into a msk::Model (SPEC §1).

#include <string>

#include "msk/model/model.hpp"

namespace msk {

/// Reads a model. Joint types: CustomJoint, WeldJoint, PinJoint, SliderJoint, UniversalJoint,
/// GimbalJoint. Constraints: CoordinateCouplerConstraint. Forces: Millard2012EquilibriumMuscle,
/// Thelen2003Muscle, Ligament, CoordinateLimitForce. Visual-only elements are ignored;
/// controllers, probes and contact geometry are ignored with a note in Model::warnings; any
/// other element throws ParseError naming the element and its line.
Model ReadOsim(const std::string& path);
/// Parses the text of a model; `name` is used in error messages.
Model ParseOsim(const std::string& name, const std::string& content);

}  // namespace msk
