#pragma once
/// @file
/// TRC marker files as OpenSim reads and writes them: a five-line header (PathFileType; the
/// DataRate/CameraRate/NumFrames/NumMarkers/Units/OrigDataRate/OrigDataStartFrame/
/// OrigNumFrames keys and their values; Frame#/Time and the marker names; X1 Y1 Z1 …), then
/// one tab-separated row per frame. A missing marker is an empty cell or NaN and stays NaN.

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

namespace base {

enum class LengthUnit { kMillimetre, kCentimetre, kMetre };

/// "mm", "cm", "m".
const char* to_string(LengthUnit unit);
/// Metres per one `unit`.
double MetresPer(LengthUnit unit);
/// Parses "mm", "cm", "m" (also "meters", "millimeters", "centimeters"); throws
/// std::invalid_argument listing the valid ones otherwise.
LengthUnit ParseLengthUnit(const std::string& text);

struct MarkerTable {
  std::string source_name;  ///< file name on the PathFileType line
  double data_rate = 0;     ///< Hz
  double camera_rate = 0;   ///< Hz
  double orig_data_rate = 0;
  int orig_data_start_frame = 1;
  int orig_num_frames = 0;
  LengthUnit units = LengthUnit::kMillimetre;
  std::vector<std::string> marker_names;
  std::vector<int> frame_numbers;  ///< size num_frames
  Eigen::VectorXd time;            ///< s, size num_frames
  /// num_frames x (3 * num_markers), in `units`, marker k in columns 3k..3k+2; NaN = missing.
  Eigen::MatrixXd positions;

  int num_frames() const { return static_cast<int>(time.size()); }
  int num_markers() const { return static_cast<int>(marker_names.size()); }
  /// Index of a marker, or -1.
  int FindMarker(const std::string& name) const;
  Eigen::Vector3d position(int i_frame, int i_marker) const { return positions.block<1, 3>(i_frame, 3 * i_marker).transpose(); }
  /// Rescales the positions to `to` and sets `units`.
  void ConvertUnits(LengthUnit to);
};

/// Reads a TRC file. Throws ParseError naming the line and column for a truncated header,
/// unknown units, a marker count that disagrees with NumMarkers, rows of the wrong width,
/// non-numeric cells, a frame count that disagrees with NumFrames, an empty or binary file.
MarkerTable ReadTrc(const std::string& path);
/// Parses the text of a TRC file; `name` is used in error messages.
MarkerTable ParseTrc(const std::string& name, std::string content);
/// Writes a TRC file atomically (missing markers as empty cells).
void WriteTrc(const std::string& path, const MarkerTable& markers, int significant_digits = 17);
/// The same to a stream (for staged outputs); an empty source_name is written as markers.trc.
void WriteTrc(std::ostream& out, const MarkerTable& markers, int significant_digits = 17);

}  // namespace base
