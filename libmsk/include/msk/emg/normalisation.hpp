#pragma once
/// @file
/// Range normalisation of sEMG intensity (docs/requirements.md §7, thesis §5.3.4): MVC normalisation gave
/// supra-maximal readings for most participants, so each participant's and channel's range
/// runs from the quietest RMS window of the relaxed hold (0.5–3.0 s into a trial) to the
/// loudest window of any trial.

#include <Eigen/Core>
#include <vector>

namespace msk {

/// One trial's RMS windows: [start, end) in seconds and the RMS of each.
struct RmsTrace {
  Eigen::VectorXd start, end, rms;
};

struct IntensityRange {
  double min = 0, max = 0;
  /// (x − min)/(max − min).
  double Normalise(double x) const { return (x - min) / (max - min); }
};

/// min: the smallest RMS of any window lying wholly inside [rest_from, rest_to] of a trial;
/// max: the largest RMS of any window of any trial. Throws std::invalid_argument when no
/// window fits the rest interval or the range is empty.
IntensityRange IntensityRangeOf(const std::vector<RmsTrace>& trials, double rest_from = 0.5, double rest_to = 3.0);

}  // namespace msk
