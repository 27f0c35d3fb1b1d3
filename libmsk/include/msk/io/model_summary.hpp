#pragma once
/// @file
/// A model's inventory for people: coordinates with joint, motion type, range (degrees for
/// rotations, as OpenSim shows them), default and state; bodies with mass and mass centre;
/// muscles with their class and the three scaled parameters; markers; and what the reader
/// skipped. What `msk-model info` prints and Python's `Model.info()` returns.

#include <string>

#include "msk/model/model.hpp"

namespace msk {

/// The report, `source` (the file it came from) on its first line.
std::string FormatModelSummary(const Model& model, const std::string& source);

}  // namespace msk
