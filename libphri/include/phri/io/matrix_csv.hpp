#pragma once
/// @file
/// Headerless numeric CSV matrices (one row per line), the layout of the movement-primitive
/// data and reference files.

#include <Eigen/Core>
#include <string>

namespace phri {

/// Throws ParseError naming the line and column for non-numeric cells or ragged rows.
Eigen::MatrixXd ReadMatrixCsv(const std::string& path);
/// Writes with 17 significant digits (an exact round trip), to a temporary file renamed into place.
void WriteMatrixCsv(const std::string& path, const Eigen::Ref<const Eigen::MatrixXd>& m);

}  // namespace phri
