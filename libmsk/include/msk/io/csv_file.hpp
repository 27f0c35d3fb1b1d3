#pragma once
/// @file
/// Numeric CSV: one header row of column names, then one row of numbers per sample (the
/// layout of the reference data and of what scripts/ reads).

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

namespace msk {

struct CsvTable {
  std::vector<std::string> labels;
  Eigen::MatrixXd values;  ///< num_rows x labels.size()

  int FindColumn(const std::string& label) const;
  /// Throws std::invalid_argument listing the labels when absent.
  int GetColumn(const std::string& label) const;
};

/// Reads a numeric CSV file; empty cells and "nan" are NaN. Throws ParseError naming the line
/// and column for rows of the wrong width or non-numeric cells.
CsvTable ReadCsv(const std::string& path);
CsvTable ParseCsv(const std::string& name, std::string content);
/// Writes a CSV file atomically with `significant_digits` digits (17: exact round trip).
void WriteCsv(const std::string& path, const CsvTable& table, int significant_digits = 17);
/// The same text to a stream (to stage several outputs that must appear together).
void WriteCsv(std::ostream& out, const CsvTable& table, int significant_digits = 17);

}  // namespace msk
