#include "msk/scale/marker_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "msk/model/kinematics.hpp"

namespace msk {
namespace {

// OpenSim's TimeSeriesTable::averageRow: the plain mean of the rows whose time lies in
// [start, end]; a missing value in any of them makes the mean missing.
Eigen::RowVectorXd AverageRow(const MarkerSamples& trial, double start, double end) {
  Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(trial.positions.cols());
  int n = 0;
  for (Eigen::Index f = 0; f < trial.time.size(); ++f)
    if (trial.time[f] >= start && trial.time[f] <= end) {
      sum += trial.positions.row(f);
      ++n;
    }
  return sum / n;
}

// OpenSim's MarkerData::averageFrames: each marker's mean over the frames of MarkerFrameRange
// that have it; with a threshold > 0, a note for each marker whose range along an axis exceeds it.
Eigen::RowVectorXd AverageFrames(const MarkerSamples& trial, double start, double end, double threshold, std::vector<std::string>& notes) {
  const auto [first, last] = MarkerFrameRange(trial.time, start, end);
  Eigen::RowVectorXd mean(trial.positions.cols());
  for (Eigen::Index m = 0; m < static_cast<Eigen::Index>(trial.names.size()); ++m) {
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    int n = 0;
    for (int f = first; f <= last; ++f) {
      const Eigen::RowVector3d p = trial.positions.block<1, 3>(f, 3 * m);
      if (p.hasNaN()) continue;
      sum += p;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      ++n;
    }
    if (threshold > 0 && n > 0 && (hi - lo).maxCoeff() > threshold)
      notes.push_back("marker '" + trial.names[static_cast<size_t>(m)] + "' moves " + std::to_string((hi - lo).maxCoeff() * 1e3) +
                      " mm over the averaged frames (max_marker_movement " + std::to_string(threshold * 1e3) + " mm)");
    mean.segment<3>(3 * m) = n > 0 ? Eigen::RowVector3d(sum / n) : Eigen::RowVector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return mean;
}

}  // namespace

MarkerPlacement PlaceMarkers(const Model& source, const MarkerSamples& trial, const std::vector<PlacementMarkerTask>& markers,
                             const std::vector<PlacementCoordinateTask>& coordinates, const MarkerPlacementOptions& options) {
  if (trial.time.size() == 0) throw std::invalid_argument("the static trial has no frames");
  const double start = std::max(options.start, trial.time[0]), end = std::min(options.end, trial.time[trial.time.size() - 1]);
  if (!(end > start))
    throw std::invalid_argument("marker placement time range [" + std::to_string(start) + ", " + std::to_string(end) +
                                "] s (within the trial) is empty: its end must come after its start");
  MarkerPlacement out;
  out.model = source;
  Model& model = out.model;
  // Markers the trial does not have leave the model (OpenSim's deleteUnusedMarkers).
  std::vector<Marker> kept;
  for (const Marker& m : model.markers) {
    if (trial.Find(m.name) >= 0) kept.push_back(m);
    else out.notes.push_back("marker '" + m.name + "' is not in the static trial: removed from the model");
  }
  model.markers = std::move(kept);

  // Weights as OpenSim gives them: a task's weight (0 for one that does not apply, which the
  // caller passes so), the reference's default 1 for a marker no task names.
  std::vector<double> weight(model.markers.size(), 1.0);
  for (const PlacementMarkerTask& t : markers) {
    const int m = model.FindMarker(t.marker);
    if (m < 0) {
      if (source.FindMarker(t.marker) < 0) throw std::invalid_argument("marker task '" + t.marker + "': the model has no such marker");
      continue;  // removed above: not in the trial
    }
    weight[static_cast<size_t>(m)] = t.weight;
  }
  std::vector<IkMarkerTask> ik_markers;
  for (size_t m = 0; m < weight.size(); ++m)
    if (weight[m] > 0) ik_markers.push_back({static_cast<int>(m), weight[m]});
  if (ik_markers.empty()) throw std::invalid_argument("no marker task names a marker that is both on the model and in the static trial");
  std::vector<IkCoordinateTask> ik_coordinates;
  for (const PlacementCoordinateTask& t : coordinates) {
    const int c = model.FindCoordinate(t.coordinate);
    if (c < 0) throw std::invalid_argument("coordinate task '" + t.coordinate + "': the model has no such coordinate");
    if (t.weight > 0) ik_coordinates.push_back({c, t.weight, t.manual ? t.value : model.coordinates[static_cast<size_t>(c)].default_value});
  }

  const Eigen::RowVectorXd targets_row = AverageRow(trial, start, end);
  Eigen::Matrix3Xd targets = Eigen::Matrix3Xd::Constant(3, static_cast<Eigen::Index>(model.markers.size()), std::numeric_limits<double>::quiet_NaN());
  for (size_t m = 0; m < model.markers.size(); ++m) targets.col(static_cast<Eigen::Index>(m)) = targets_row.segment<3>(3 * trial.Find(model.markers[m].name)).transpose();
  // One frame from the default pose: Levenberg-Marquardt gets as many iterations as it needs.
  IkOptions ik_options = options.ik;
  ik_options.max_iterations = std::max(ik_options.max_iterations, 5000);
  out.q = model.DefaultCoordinates();
  // From the default pose, which can be far from the trial's (MarkerIk::SolveFromStarts).
  MarkerIk ik(model, ik_markers, ik_coordinates, ik_options);
  out.fit = ik.SolveFromStarts(targets, out.q);

  if (options.move_markers) {
    const Eigen::RowVectorXd where = AverageFrames(trial, start, end, options.max_marker_movement, out.notes);
    KinematicsWorkspace ws(model);
    CalcBodyPoses(model, ws, out.q);
    for (Marker& m : model.markers) {
      if (m.fixed) continue;
      const Eigen::Vector3d p = where.segment<3>(3 * trial.Find(m.name)).transpose();
      if (p.hasNaN()) {
        out.notes.push_back("marker '" + m.name + "' has no position in the static trial's time range: not moved");
        continue;
      }
      m.location = ws.X_GB[static_cast<size_t>(m.body)].inverse() * p;
    }
  }
  return out;
}

}  // namespace msk
