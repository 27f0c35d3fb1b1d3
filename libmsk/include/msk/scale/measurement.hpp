#pragma once
/// @file
/// OpenSim's ScaleTool measurements (ModelScaler, docs/scaling.md §2): a body's scale factor
/// along some of its axes from the distances between pairs of markers, experimental over model.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "msk/model/model.hpp"
#include "msk/scale/model_scaling.hpp"

namespace msk {

/// Marker trajectories in metres (a static trial), as the scaling steps read them.
struct MarkerSamples {
  std::vector<std::string> names;
  Eigen::VectorXd time;       ///< s, increasing
  Eigen::MatrixXd positions;  ///< frames × 3·markers, m, NaN = missing
  int Find(const std::string& name) const;
};

struct MarkerPair {
  std::string first, second;
};

/// Which of a body's axes a measurement scales.
struct MeasurementAxes {
  std::string segment;
  std::array<bool, 3> axes{false, false, false};  ///< X, Y, Z
};

struct Measurement {
  std::string name;
  bool apply = true;
  std::vector<MarkerPair> pairs;
  std::vector<MeasurementAxes> bodies;
};

/// OpenSim's MarkerData::findFrameRange: the last frame at or before `start`, through the first
/// frame at or after `end` (the whole trial where none is). Throws std::invalid_argument if
/// start > end.
std::pair<int, int> MarkerFrameRange(const Eigen::VectorXd& time, double start, double end);

/// The measurement's scale factor: over its marker pairs, the mean of (the pair's distance
/// averaged over frames [first, last] of `trial`) / (their distance on the model at its default
/// pose). NaN, with a reason in `why`, when a marker is missing from the model or the trial, or
/// the measurement has no pairs (OpenSim then leaves the measurement out with a warning).
double MeasurementScaleFactor(const Model& model, const MarkerSamples& trial, int first, int last, const Measurement& measurement,
                              std::string* why = nullptr);

/// Writes `factor` into the named axes of each of the measurement's bodies in `scales` (adding
/// an entry at 1, 1, 1 for a body the set does not hold yet).
void ApplyMeasurement(const Measurement& measurement, double factor, std::vector<BodyScale>& scales);

}  // namespace msk
