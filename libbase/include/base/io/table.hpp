#pragma once
/// @file
/// The one in-memory table of the toolkit: a time column, named data columns and the header
/// metadata of OpenSim's Storage/Motion files (.sto, .mot).

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace base {

/// A time series as OpenSim writes it. `values` has one row per frame and one column per
/// label (size num_frames x num_columns), as in the file; `time` has num_frames entries.
/// Angles are in whatever unit the file used: `in_degrees` says which, and converting needs a
/// model (only rotational coordinates are angles), so no reader converts silently.
struct Table {
  std::string name;                 ///< first header line, e.g. "Coordinates"
  std::vector<std::pair<std::string, std::string>> metadata;  ///< key=value lines other than
                                    ///< nRows, nColumns and inDegrees, in file order
  std::vector<std::string> comments;  ///< free header lines, in file order
  bool in_degrees = false;
  std::vector<std::string> labels;  ///< data column labels, time excluded
  Eigen::VectorXd time;             ///< s, size num_frames
  Eigen::MatrixXd values;           ///< num_frames x num_columns

  int num_frames() const { return static_cast<int>(time.size()); }
  int num_columns() const { return static_cast<int>(labels.size()); }
  /// Index of a column, or -1 if there is none with that label.
  int FindColumn(const std::string& label) const;
  /// Index of a column; throws std::invalid_argument listing the labels when absent.
  int GetColumn(const std::string& label) const;
  /// Value of a metadata key, or `fallback` when absent.
  std::string GetMetadata(const std::string& key, const std::string& fallback = "") const;
  void SetMetadata(const std::string& key, const std::string& value);
  /// Column `column` at time t by linear interpolation between the frames around t (held at
  /// the first or last frame outside them; exact where the column is constant). Needs a frame.
  double ValueAt(int column, double t) const;
};

}  // namespace base
