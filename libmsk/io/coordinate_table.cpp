#include "msk/io/coordinate_table.hpp"

#include <cmath>
#include <stdexcept>

#include "msk/model/kinematics.hpp"

namespace msk {
namespace {
constexpr double kRadPerDeg = M_PI / 180.0;

std::string CoordinateNameOfColumn(const std::string& label) {
  // OpenSim 4 states tables: "/jointset/elbow/elbow_flexion/value".
  std::string s = label;
  const std::string suffix = "/value";
  if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
    s = s.substr(0, s.size() - suffix.size());
  const size_t slash = s.find_last_of('/');
  return slash == std::string::npos ? s : s.substr(slash + 1);
}
}  // namespace

bool IsStoredInDegrees(const Model& model, int i) { return model.coordinates[i].motion_type == MotionType::kRotational; }

int FindCoordinateColumn(const Model& model, const Table& table, int i) {
  int found = -1;
  for (int c = 0; c < table.num_columns(); ++c)
    if (model.FindCoordinate(CoordinateNameOfColumn(table.labels[static_cast<size_t>(c)])) == i) found = c;
  return found;
}

Eigen::MatrixXd CoordinatesFromTable(const Model& model, const Table& table) {
  const int nq = model.num_coordinates();
  Eigen::MatrixXd q(nq, table.num_frames());
  const Eigen::VectorXd defaults = model.DefaultCoordinates();
  for (int f = 0; f < table.num_frames(); ++f) q.col(f) = defaults;
  for (int c = 0; c < table.num_columns(); ++c) {
    const int i = model.FindCoordinate(CoordinateNameOfColumn(table.labels[c]));
    if (i < 0) continue;
    const double scale = table.in_degrees && IsStoredInDegrees(model, i) ? kRadPerDeg : 1.0;
    for (int f = 0; f < table.num_frames(); ++f)
      if (!std::isfinite(table.values(f, c)))  // a coordinate cannot be missing: every stage needs the pose
        throw std::invalid_argument("coordinate '" + table.labels[static_cast<size_t>(c)] + "' is not finite at t = " + std::to_string(table.time[f]) +
                                    " s (row " + std::to_string(f + 1) + ")");
    q.row(i) = table.values.col(c).transpose() * scale;
  }
  for (int f = 0; f < table.num_frames(); ++f) ApplyCouplers(model, q.col(f));
  return q;
}

Table TableFromCoordinates(const Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, bool in_degrees) {
  if (q.rows() != model.num_coordinates() || q.cols() != time.size())
    throw std::invalid_argument("TableFromCoordinates: q is " + std::to_string(q.rows()) + "x" + std::to_string(q.cols()) +
                                ", expected " + std::to_string(model.num_coordinates()) + "x" + std::to_string(time.size()));
  Table t;
  t.name = "Coordinates";
  t.in_degrees = in_degrees;
  t.time = time;
  t.values.resize(time.size(), model.num_coordinates());
  for (int i = 0; i < model.num_coordinates(); ++i) {
    t.labels.push_back(model.coordinates[i].name);
    const double scale = in_degrees && IsStoredInDegrees(model, i) ? 1.0 / kRadPerDeg : 1.0;
    t.values.col(i) = q.row(i).transpose() * scale;
  }
  t.comments.push_back("Units are S.I. units (second, meters, Newtons, ...)");
  if (in_degrees) t.comments.push_back("Angles are in degrees.");
  return t;
}

}  // namespace msk
