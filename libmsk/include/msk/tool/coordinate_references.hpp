#pragma once
/// @file
/// The values OpenSim's IK tool and MarkerPlacer track for coordinate tasks of value_type
/// from_file: each coordinate's column of the setup's <coordinate_file> through the natural
/// quintic spline OpenSim fits to it (GCVSplineSet of degree 5, no smoothing; exact at the
/// file's rows), at the times asked for. A rotational column of an inDegrees=yes file is in
/// degrees (OpenSim 4.6 converts every rotational column, even of a file in radians, since the
/// check is a debug assertion; a file in radians is read as radians here).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/model/model.hpp"

namespace msk {

/// coordinates.size() x times.size() values (rad or m) of the model coordinates `coordinates`
/// in `file`, columns matched by name or OpenSim 4 path (".../<name>/value"). Throws ParseError
/// naming the file for a file that does not read, fewer than 3 rows, or a coordinate it has
/// no column for.
Eigen::MatrixXd CoordinateFileValues(const Model& model, const std::string& file, const std::vector<int>& coordinates,
                                     const std::vector<double>& times);

}  // namespace msk
