#pragma once
/// @file
/// Which frames of a time column a tool's time range selects: the one place the tools' time
/// ranges are applied.

#include <Eigen/Core>
#include <string>
#include <vector>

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

/// The frame indices of a range, every `step`-th from its first (a tool's --every).
std::vector<int> FrameIndices(FrameRange range, int step = 1);

/// The frames OpenSim's IK tool runs for [t_start, t_end]: those whose time lies inside it
/// (within 1e-9 s). Throws std::invalid_argument when the range is reversed, lies outside the
/// times or holds no frame.
FrameRange SelectFramesInside(const Eigen::Ref<const Eigen::VectorXd>& time, double t_start, double t_end);

enum class FrameRule {
  kAnalysis,  ///< SelectFrames: OpenSim's ID, SO and Analyze tools
  kInside,    ///< SelectFramesInside: OpenSim's IK tool
};

/// What every tool does with its optional --time-range / setup time range: all frames when
/// `range` is empty, else the frames `rule` selects. A range that is not two numbers is a usage
/// error (std::invalid_argument); one the data does not cover is a ParseError naming `file`.
FrameRange SelectTimeRange(const Eigen::Ref<const Eigen::VectorXd>& time, const std::vector<double>& range, const std::string& file,
                           FrameRule rule);

}  // namespace msk
