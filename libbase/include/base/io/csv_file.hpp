#pragma once
/// @file
/// Numeric CSV: one header row of column names, then one row of numbers per sample (the
/// layout of the reference data and of what scripts/ reads).

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

namespace base {

struct CsvTable {
  std::vector<std::string> labels;
  Eigen::MatrixXd values;  ///< num_rows x labels.size()

  int FindColumn(const std::string& label) const;
  /// Throws std::invalid_argument listing the labels when absent.
  int GetColumn(const std::string& label) const;
};

/// A table from rows of numbers, one per row, each as long as `labels` (throws
/// std::invalid_argument naming the row otherwise).
CsvTable CsvTableFromRows(const std::vector<std::string>& labels, const std::vector<std::vector<double>>& rows);

/// What a cell may hold besides a finite number. A cell that is infinite or beyond ±1e12 is
/// always an error (a corrupt value that would stall or overflow what reads it).
enum class CsvMissing {
  kRefused,  ///< every cell a finite number: what the tools read (a NaN would reach an algorithm)
  kAllowed,  ///< empty cells and "nan" are NaN (missing samples in reference data)
};

/// Reads a numeric CSV file. Throws ParseError naming the line and column for rows of the
/// wrong width, non-numeric cells, and cells that `missing` does not allow.
CsvTable ReadCsv(const std::string& path, CsvMissing missing = CsvMissing::kRefused);
CsvTable ParseCsv(const std::string& name, std::string content, CsvMissing missing = CsvMissing::kRefused);
/// Writes a CSV file atomically with `significant_digits` digits (17: exact round trip).
void WriteCsv(const std::string& path, const CsvTable& table, int significant_digits = 17);
/// The same text to a stream (to stage several outputs that must appear together).
void WriteCsv(std::ostream& out, const CsvTable& table, int significant_digits = 17);

}  // namespace base
