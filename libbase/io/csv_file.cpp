#include "base/io/csv_file.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "io/internal/column_lookup.hpp"

#include "io/internal/text_lines.hpp"
#include "base/io/atomic_file.hpp"

namespace base {
namespace {

CsvTable ParseCsv(const internal::TextLines& lines, CsvMissing missing) {
  int i = 0;
  while (i < lines.size() && internal::Trim(lines.line(i)).empty()) ++i;
  if (i >= lines.size()) throw ParseError(lines.file(), "empty file; expected a CSV header row");
  CsvTable t;
  for (const auto& tok : internal::SplitCommas(lines.line(i))) {
    if (tok.text.empty()) lines.Fail(i, tok.column, "empty column name in the CSV header");
    t.labels.emplace_back(tok.text);
  }
  const int width = static_cast<int>(t.labels.size());
  std::vector<double> cells;
  int rows = 0;
  for (++i; i < lines.size(); ++i) {
    if (internal::Trim(lines.line(i)).empty()) continue;
    const auto tokens = internal::SplitCommas(lines.line(i));
    if (static_cast<int>(tokens.size()) != width)
      lines.Fail(i, 0, "row has " + std::to_string(tokens.size()) + " columns; expected " + std::to_string(width) +
                           " as in the header");
    for (const auto& tok : tokens) {
      const double v = tok.text.empty() ? std::numeric_limits<double>::quiet_NaN() : internal::ParseNumber(lines, i, tok);
      if (std::isnan(v)) {
        if (missing == CsvMissing::kRefused) lines.Fail(i, tok.column, tok.text.empty() ? "empty cell; expected a number" : "value is not finite (nan)");
      } else if (!(std::abs(v) <= 1e12)) {
        lines.Fail(i, tok.column, "value " + std::string(tok.text.substr(0, 40)) + " is infinite or beyond ±1e12");
      }
      cells.push_back(v);
    }
    ++rows;
  }
  t.values.resize(rows, width);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < width; ++c) t.values(r, c) = cells[static_cast<size_t>(r) * width + c];
  return t;
}

}  // namespace

int CsvTable::FindColumn(const std::string& label) const { return internal::FindLabel(labels, label); }

int CsvTable::GetColumn(const std::string& label) const { return internal::GetLabel(labels, label); }

CsvTable ReadCsv(const std::string& path, CsvMissing missing) { return ParseCsv(internal::TextLines(path), missing); }

CsvTable ParseCsv(const std::string& name, std::string content, CsvMissing missing) {
  return ParseCsv(internal::TextLines(name, std::move(content)), missing);
}

void WriteCsv(const std::string& path, const CsvTable& t, int digits) {
  WriteFileAtomically(path, [&](std::ostream& out) { WriteCsv(out, t, digits); });
}

void WriteCsv(std::ostream& out, const CsvTable& t, int digits) {
  if (t.values.cols() != static_cast<Eigen::Index>(t.labels.size()))
    throw std::invalid_argument("WriteCsv: " + std::to_string(t.labels.size()) + " labels but " +
                                std::to_string(t.values.cols()) + " columns");
  {
    for (size_t c = 0; c < t.labels.size(); ++c) out << (c ? "," : "") << t.labels[c];
    out << "\n";
    char buf[64];
    for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
      for (Eigen::Index c = 0; c < t.values.cols(); ++c) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, t.values(r, c));
        out << (c ? "," : "") << buf;
      }
      out << "\n";
    }
  }
}

CsvTable CsvTableFromRows(const std::vector<std::string>& labels, const std::vector<std::vector<double>>& rows) {
  CsvTable t;
  t.labels = labels;
  t.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(labels.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != labels.size())
      throw std::invalid_argument("CSV table: row " + std::to_string(i + 1) + " has " + std::to_string(rows[i].size()) + " values for " +
                                  std::to_string(labels.size()) + " columns");
    for (size_t j = 0; j < labels.size(); ++j) t.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  }
  return t;
}

}  // namespace base
