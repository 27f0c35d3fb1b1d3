#pragma once
/// @file
/// The inputs every dynamics tool reads the same way: a motion (.mot/.sto) checked for
/// increasing time, its coordinates smoothed and differentiated as OpenSim does, and optional
/// external loads (OpenSim ExternalLoads XML + data file).

#include <string>

#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/external_loads.hpp"
#include "msk/core/table.hpp"
#include "msk/model/model.hpp"

namespace msk {

struct MotionInputs {
  Table motion;
  SmoothedCoordinates smoothed;  ///< frames x coordinates
  ExternalLoadSet loads;         ///< empty without a loads file
};

/// Throws msk::ParseError naming the file for too few frames, non-increasing time or data the
/// smoothing cannot take.
MotionInputs ReadMotionInputs(const Model& model, const std::string& coordinates, double lowpass_hz, const std::string& external_loads,
                              AccelerationSource source = msk::AccelerationSource::kCoordinateSpline);

}  // namespace msk
