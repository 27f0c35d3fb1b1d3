#pragma once
/// @file
/// Which frames of a time column a tool's time range selects.

#include <Eigen/Core>
#include <string>

namespace msk {

struct FrameRange {
  int first = 0, last = -1;  ///< inclusive indices; empty when last < first
  int size() const { return last - first + 1; }
};

/// The frames OpenSim's ID and Analyze tools run for [t_start, t_end]
/// (Storage::findFrameRange): from the last frame at or before t_start (the first frame if
/// none) to the last frame at or before t_end, each compared within 1e-9 s of rounding.
/// Throws std::invalid_argument when the range is reversed or lies outside the times.
FrameRange SelectFrames(const Eigen::Ref<const Eigen::VectorXd>& time, double t_start, double t_end);

}  // namespace msk
