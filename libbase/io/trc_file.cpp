#include "base/io/trc_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <algorithm>
#include <map>
#include <ostream>
#include <stdexcept>

#include "io/internal/text_lines.hpp"
#include "base/io/atomic_file.hpp"

namespace base {
namespace {

using internal::TextLines;
using internal::Token;

constexpr int kHeaderLines = 5;

MarkerTable ParseTrc(const TextLines& lines) {
  if (lines.size() == 0) throw ParseError(lines.file(), "empty file; expected a TRC header starting with 'PathFileType'");
  MarkerTable m;
  const auto first = internal::SplitTabs(lines.line(0));
  // "PathFileType" then a tab, or spaces as some writers use (OpenSim reads both).
  const std::string_view head = first.empty() ? std::string_view() : first[0].text;
  const bool path_file_type = head.substr(0, 12) == "PathFileType" && (head.size() == 12 || head[12] == ' ');
  if (!path_file_type) lines.Fail(0, 1, "not a TRC file: the first line must start with 'PathFileType'");
  if (first.size() >= 4) m.source_name = std::string(first[3].text);
  if (lines.size() < kHeaderLines)
    lines.Fail(lines.size() - 1, 0, "truncated TRC header: expected 5 header lines, found " + std::to_string(lines.size()));

  auto keys = internal::SplitTabs(lines.line(1));
  auto values = internal::SplitTabs(lines.line(2));
  // Some writers pad the value line with extra tabs ("100.0\t\t100.0\t\t…", as in the
  // opensim-models walking trials): with as many values as keys once empty cells are dropped,
  // they pair in order.
  auto filled = [](std::vector<internal::Token> t) {
    t.erase(std::remove_if(t.begin(), t.end(), [](const internal::Token& x) { return x.text.empty(); }), t.end());
    return t;
  };
  if (values.size() != keys.size() && filled(values).size() == filled(keys).size()) {
    keys = filled(keys);
    values = filled(values);
  }
  std::map<std::string, std::pair<Token, int>> header;  // key -> (value token, index)
  for (size_t k = 0; k < keys.size(); ++k) {
    if (keys[k].text.empty()) continue;
    if (k >= values.size() || values[k].text.empty())
      lines.Fail(2, k < values.size() ? values[k].column : 0,
                 "no value for header key '" + std::string(keys[k].text) + "' (line 2)");
    header[std::string(keys[k].text)] = {values[k], static_cast<int>(k)};
  }
  auto require = [&](const char* key) -> const Token& {
    auto it = header.find(key);
    if (it == header.end()) lines.Fail(1, 0, std::string("TRC header has no '") + key + "' key");
    return it->second.first;
  };
  m.data_rate = internal::ParseNumber(lines, 2, require("DataRate"), "DataRate");
  m.camera_rate = header.count("CameraRate") ? internal::ParseNumber(lines, 2, header["CameraRate"].first, "CameraRate") : m.data_rate;
  const long num_frames = internal::ParseInteger(lines, 2, require("NumFrames"), "NumFrames");
  const long num_markers = internal::ParseInteger(lines, 2, require("NumMarkers"), "NumMarkers");
  const Token& units = require("Units");
  try {
    m.units = ParseLengthUnit(std::string(units.text));
  } catch (const std::invalid_argument& e) {
    lines.Fail(2, units.column, e.what());
  }
  m.orig_data_rate = header.count("OrigDataRate") ? internal::ParseNumber(lines, 2, header["OrigDataRate"].first) : m.data_rate;
  m.orig_data_start_frame = header.count("OrigDataStartFrame")
                                ? static_cast<int>(internal::ParseInteger(lines, 2, header["OrigDataStartFrame"].first))
                                : 1;
  m.orig_num_frames = header.count("OrigNumFrames") ? static_cast<int>(internal::ParseInteger(lines, 2, header["OrigNumFrames"].first))
                                                    : static_cast<int>(num_frames);
  if (num_frames < 0 || num_markers < 0) lines.Fail(2, 0, "NumFrames and NumMarkers must not be negative");

  const auto names = internal::SplitTabs(lines.line(3));
  if (names.size() < 2 || names[0].text != "Frame#" || names[1].text != "Time")
    lines.Fail(3, 1, "expected the marker-name row to start with 'Frame#' and 'Time'");
  for (size_t k = 2; k < names.size(); ++k)
    if (!names[k].text.empty()) m.marker_names.emplace_back(names[k].text);
  if (static_cast<long>(m.marker_names.size()) != num_markers)
    lines.Fail(3, 0,
               "the marker-name row has " + std::to_string(m.marker_names.size()) + " names but NumMarkers is " +
                   std::to_string(num_markers));

  const int width = 2 + 3 * static_cast<int>(num_markers);
  std::vector<double> cells;
  int n_rows = 0;
  for (int i = kHeaderLines; i < lines.size(); ++i) {
    const std::string_view line = lines.line(i);
    if (internal::Trim(line).empty()) continue;
    auto tokens = line.find('\t') != std::string_view::npos ? internal::SplitTabs(line) : internal::SplitWhitespace(line);
    // A trailing tab leaves one empty field after the last coordinate.
    while (static_cast<int>(tokens.size()) > width && tokens.back().text.empty()) tokens.pop_back();
    if (static_cast<int>(tokens.size()) != width)
      lines.Fail(i, 0,
                 "row has " + std::to_string(tokens.size()) + " columns; expected " + std::to_string(width) +
                     " (Frame#, Time and X/Y/Z of " + std::to_string(num_markers) + " markers)");
    m.frame_numbers.push_back(static_cast<int>(std::lround(internal::ParseNumber(lines, i, tokens[0], "frame number"))));
    const double t_row = internal::ParseNumber(lines, i, tokens[1], "time");
    if (!std::isfinite(t_row)) lines.Fail(i, tokens[1].column, "time is not finite");
    if (n_rows > 0 && !(t_row > cells[cells.size() - static_cast<size_t>(width - 1)]))
      lines.Fail(i, tokens[1].column, "time must increase: " + std::string(tokens[1].text.substr(0, 40)) + " after " +
                                          std::to_string(cells[cells.size() - static_cast<size_t>(width - 1)]));
    cells.push_back(t_row);
    for (int k = 2; k < width; ++k) {
      const auto& t = tokens[k];
      // Empty cells and NaN (some exporters write it) are missing markers; anything beyond
      // ±1e7 (10 km in mm) is a corrupt cell, which would freeze the IK on a pose.
      double v = t.text.empty() ? std::numeric_limits<double>::quiet_NaN() : internal::ParseNumber(lines, i, t, "marker coordinate");
      if (!std::isnan(v) && !(std::abs(v) <= 1e7))
        lines.Fail(i, t.column, "marker coordinate " + std::string(t.text.substr(0, 40)) + " is not finite or beyond ±1e7");
      cells.push_back(v);
    }
    ++n_rows;
  }
  if (n_rows != num_frames)
    lines.Fail(2, require("NumFrames").column,
               "NumFrames is " + std::to_string(num_frames) + " but the file has " + std::to_string(n_rows) +
                   " data rows (truncated?)");
  const int w = width - 1;
  m.time.resize(n_rows);
  m.positions.resize(n_rows, w - 1);
  for (int r = 0; r < n_rows; ++r) {
    m.time[r] = cells[static_cast<size_t>(r) * w];
    for (int c = 1; c < w; ++c) m.positions(r, c - 1) = cells[static_cast<size_t>(r) * w + c];
  }
  return m;
}

void PrintTrcNumber(std::ostream& out, double v, int digits) {
  if (std::isnan(v)) return;  // missing marker: empty cell
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  out << buf;
}

}  // namespace

const char* to_string(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMillimetre: return "mm";
    case LengthUnit::kCentimetre: return "cm";
    case LengthUnit::kMetre: return "m";
  }
  return "?";
}

double MetresPer(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMillimetre: return 1e-3;
    case LengthUnit::kCentimetre: return 1e-2;
    case LengthUnit::kMetre: return 1.0;
  }
  return 1.0;
}

LengthUnit ParseLengthUnit(const std::string& text) {
  if (text == "mm" || text == "millimeters" || text == "millimetres") return LengthUnit::kMillimetre;
  if (text == "cm" || text == "centimeters" || text == "centimetres") return LengthUnit::kCentimetre;
  if (text == "m" || text == "meters" || text == "metres") return LengthUnit::kMetre;
  throw std::invalid_argument("unknown length unit '" + text + "'; expected one of: mm, cm, m");
}

int MarkerTable::FindMarker(const std::string& name) const {
  for (size_t i = 0; i < marker_names.size(); ++i)
    if (marker_names[i] == name) return static_cast<int>(i);
  return -1;
}

void MarkerTable::ConvertUnits(LengthUnit to) {
  positions *= MetresPer(units) / MetresPer(to);
  units = to;
}

MarkerTable ReadTrc(const std::string& path) { return ParseTrc(TextLines(path)); }

MarkerTable ParseTrc(const std::string& name, std::string content) { return ParseTrc(TextLines(name, std::move(content))); }

void WriteTrc(std::ostream& out, const MarkerTable& m, int digits) {
  if (m.positions.rows() != m.time.size() || m.positions.cols() != 3 * m.num_markers() ||
      static_cast<int>(m.frame_numbers.size()) != m.num_frames())
    throw std::invalid_argument("WriteTrc: sizes disagree: " + std::to_string(m.num_frames()) + " times, " +
                                std::to_string(m.frame_numbers.size()) + " frame numbers, positions " +
                                std::to_string(m.positions.rows()) + "x" + std::to_string(m.positions.cols()) +
                                " for " + std::to_string(m.num_markers()) + " markers");
  out.precision(15);
  const std::string name = m.source_name.empty() ? std::string("markers.trc") : m.source_name;
  out << "PathFileType\t4\t(X/Y/Z)\t" << name << "\n";
  out << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
  out << m.data_rate << "\t" << m.camera_rate << "\t" << m.num_frames() << "\t" << m.num_markers() << "\t"
      << to_string(m.units) << "\t" << m.orig_data_rate << "\t" << m.orig_data_start_frame << "\t"
      << m.orig_num_frames << "\n";
  out << "Frame#\tTime";
  for (const auto& n : m.marker_names) out << "\t" << n << "\t\t";
  out << "\n\t";
  for (int k = 1; k <= m.num_markers(); ++k) out << "\tX" << k << "\tY" << k << "\tZ" << k;
  out << "\n\n";
  for (int r = 0; r < m.num_frames(); ++r) {
    out << m.frame_numbers[r] << "\t";
    PrintTrcNumber(out, m.time[r], digits);
    for (int c = 0; c < m.positions.cols(); ++c) {
      out << "\t";
      PrintTrcNumber(out, m.positions(r, c), digits);
    }
    out << "\n";
  }
}

void WriteTrc(const std::string& path, const MarkerTable& m, int digits) {
  MarkerTable named = m;
  if (named.source_name.empty()) named.source_name = std::filesystem::path(path).filename().string();
  WriteFileAtomically(path, [&](std::ostream& out) { WriteTrc(out, named, digits); });
}

}  // namespace base
