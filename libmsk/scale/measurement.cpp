#include "msk/scale/measurement.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "msk/model/kinematics.hpp"

namespace msk {

int MarkerSamples::Find(const std::string& name) const {
  for (size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}

std::pair<int, int> MarkerFrameRange(const Eigen::VectorXd& time, double start, double end) {
  if (start > end) throw std::invalid_argument("time range: start " + std::to_string(start) + " s is after end " + std::to_string(end) + " s");
  const int n = static_cast<int>(time.size());
  int first = 0, last = n - 1;
  for (int i = n - 1; i >= 0; --i)
    if (time[i] <= start) {
      first = i;
      break;
    }
  // SimTK::Zero is 0: the first frame at or after the end.
  for (int i = first; i < n; ++i)
    if (time[i] >= end) {
      last = i;
      break;
    }
  return {first, last};
}

double MeasurementScaleFactor(const Model& model, const MarkerSamples& trial, int first, int last, const Measurement& m, std::string* why) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return nan;
  };
  if (m.pairs.empty()) return fail("it has no marker pairs");
  KinematicsWorkspace ws(model);
  CalcBodyPoses(model, ws, model.DefaultCoordinates());
  double sum = 0;
  for (const MarkerPair& p : m.pairs) {
    const int a = model.FindMarker(p.first), b = model.FindMarker(p.second);
    if (a < 0) return fail("the model has no marker '" + p.first + "'");
    if (b < 0) return fail("the model has no marker '" + p.second + "'");
    const Marker &ma = model.markers[static_cast<size_t>(a)], &mb = model.markers[static_cast<size_t>(b)];
    const double model_length = (ws.X_GB[static_cast<size_t>(ma.body)] * ma.location - ws.X_GB[static_cast<size_t>(mb.body)] * mb.location).norm();
    const int ea = trial.Find(p.first), eb = trial.Find(p.second);
    if (ea < 0) return fail("the marker file has no marker '" + p.first + "'");
    if (eb < 0) return fail("the marker file has no marker '" + p.second + "'");
    double length = 0;
    for (int f = first; f <= last; ++f)
      length += (trial.positions.block<1, 3>(f, 3 * eb) - trial.positions.block<1, 3>(f, 3 * ea)).norm();
    length /= (last - first + 1);
    if (std::isnan(length)) return fail("marker '" + p.first + "' or '" + p.second + "' is missing in a frame of the time range");
    sum += length / model_length;
  }
  return sum / static_cast<double>(m.pairs.size());
}

void ApplyMeasurement(const Measurement& m, double factor, std::vector<BodyScale>& scales) {
  for (const MeasurementAxes& b : m.bodies) {
    BodyScale* entry = nullptr;
    for (BodyScale& s : scales)
      if (s.segment == b.segment) entry = &s;
    if (!entry) {
      scales.push_back({b.segment, Eigen::Vector3d::Ones()});
      entry = &scales.back();
    }
    for (int k = 0; k < 3; ++k)
      if (b.axes[static_cast<size_t>(k)]) entry->factors[k] = factor;
  }
}

}  // namespace msk
