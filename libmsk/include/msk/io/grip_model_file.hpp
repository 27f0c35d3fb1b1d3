#pragma once
/// @file
/// The grip model file (JSON) that `msk-emg fit-grip` writes and `msk-emg apply-grip` and the
/// trial manifest's "grip_model" read: the four parameters of msk::GripModel plus, optionally,
/// the fit's statistics (ignored on reading).

#include <string>

#include "msk/emg/grip_model.hpp"

namespace msk {

/// Reads knee_force, knee_activation, slope_low and slope_high. Throws ParseError naming the
/// file and the field when the file is not JSON, a field is missing or not a number, or a
/// value is out of range (see CheckGripModel).
GripModel ReadGripModel(const std::string& path);

/// The ranges every reader of a grip model enforces, so that no model reaches the inverse it
/// would divide by zero in: the knee finite and within ±10 of the unit square (a fit may put it
/// slightly outside), both slopes in [1e-9, 1e6]. Throws ParseError(file, "<where>knee_force
/// is …; expected …"); `where` prefixes the field name (e.g. "grip_model.").
void CheckGripModel(const GripModel& m, const std::string& file, const std::string& where = "");

}  // namespace msk
