#include "msk/tool/coordinate_references.hpp"

#include <cmath>

#include "msk/core/error.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/storage_file.hpp"

namespace msk {

Eigen::MatrixXd CoordinateFileValues(const Model& model, const std::string& file, const std::vector<int>& coordinates,
                                     const std::vector<double>& times) {
  const Table table = ReadStorage(file);
  if (table.num_frames() < 3) throw ParseError(file, "a coordinate file needs at least 3 rows for its splines, found " + std::to_string(table.num_frames()));
  Eigen::MatrixXd columns(table.num_frames(), static_cast<Eigen::Index>(coordinates.size()));
  for (size_t k = 0; k < coordinates.size(); ++k) {
    const int i = coordinates[k], c = FindCoordinateColumn(model, table, i);
    const Coordinate& coordinate = model.coordinates[static_cast<size_t>(i)];
    if (c < 0) throw ParseError(file, "no column for coordinate '" + coordinate.name + "', which a coordinate task takes from_file");
    const double scale = table.in_degrees && IsStoredInDegrees(model, i) ? M_PI / 180 : 1.0;
    columns.col(static_cast<Eigen::Index>(k)) = table.values.col(c) * scale;
    if (!columns.col(static_cast<Eigen::Index>(k)).allFinite()) throw ParseError(file, "coordinate '" + coordinate.name + "' is not finite in every row");
  }
  try {
    return QuinticSplineValues(table.time, columns, times).transpose();
  } catch (const std::invalid_argument& e) {  // times that do not increase
    throw ParseError(file, e.what());
  }
}

}  // namespace msk
