#include "base/io/storage_file.hpp"

#include <cmath>
#include <cctype>
#include <cstdio>
#include <optional>
#include <ostream>

#include "io/internal/text_lines.hpp"
#include "base/io/atomic_file.hpp"

namespace base {
namespace {

using internal::TextLines;
using internal::Token;

std::string Lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

struct HeaderCounts {
  std::optional<long> rows;
  int rows_line = -1;
  std::optional<long> columns;
  int columns_line = -1;
};

Table ParseStorage(const TextLines& lines) {
  if (lines.size() == 0) throw ParseError(lines.file(), "empty file; expected an OpenSim Storage header ending in 'endheader'");
  Table table;
  HeaderCounts counts;
  int i = 0;
  bool found_end = false;
  for (; i < lines.size(); ++i) {
    const std::string_view raw = lines.line(i);
    const std::string_view line = internal::Trim(raw);
    if (Lower(line) == "endheader") {
      found_end = true;
      ++i;
      break;
    }
    const size_t eq = line.find('=');
    if (eq != std::string_view::npos) {
      const std::string key(internal::Trim(line.substr(0, eq)));
      const std::string value(internal::Trim(line.substr(eq + 1)));
      const Token value_token{internal::Trim(line.substr(eq + 1)), static_cast<int>(eq) + 2};
      if (key == "nRows") {
        counts.rows = internal::ParseInteger(lines, i, value_token, "nRows");
        counts.rows_line = i;
      } else if (key == "nColumns") {
        counts.columns = internal::ParseInteger(lines, i, value_token, "nColumns");
        counts.columns_line = i;
      } else if (key == "inDegrees") {
        const std::string v = Lower(value);
        if (v != "yes" && v != "no")
          lines.Fail(i, value_token.column, "inDegrees must be 'yes' or 'no', not '" + value + "'");
        table.in_degrees = v == "yes";
      } else {
        table.SetMetadata(key, value);
      }
      continue;
    }
    // OpenSim 3 keys separated by white space.
    const auto words = internal::SplitWhitespace(line);
    if (words.size() == 2 && words[0].text == "datarows") {
      counts.rows = internal::ParseInteger(lines, i, words[1], "datarows");
      counts.rows_line = i;
      continue;
    }
    if (words.size() == 2 && words[0].text == "datacolumns") {
      counts.columns = internal::ParseInteger(lines, i, words[1], "datacolumns");
      counts.columns_line = i;
      continue;
    }
    if (i == 0 && table.name.empty()) {
      table.name = std::string(line);
      continue;
    }
    if (!words.empty() && words[0].text == "range") {
      table.SetMetadata("range", std::string(internal::Trim(line.substr(5))));
      continue;
    }
    table.comments.emplace_back(line);
  }
  if (!found_end)
    lines.Fail(lines.size() - 1, 0, "header has no 'endheader' line (truncated or not a .sto/.mot file)");
  while (i < lines.size() && internal::Trim(lines.line(i)).empty()) ++i;
  if (i >= lines.size()) lines.Fail(lines.size() - 1, 0, "no column labels after 'endheader'");

  const int label_line = i;
  const std::string_view label_text = lines.line(i);
  const auto label_tokens = label_text.find('\t') != std::string_view::npos ? internal::SplitTabs(label_text)
                                                                            : internal::SplitWhitespace(label_text);
  std::vector<Token> labels;
  for (const auto& t : label_tokens)
    if (!t.text.empty()) labels.push_back(t);
  if (labels.empty() || Lower(labels[0].text) != "time")
    lines.Fail(i, labels.empty() ? 1 : labels[0].column,
               "first column label must be 'time', found '" + (labels.empty() ? std::string() : std::string(labels[0].text)) + "'");
  for (size_t k = 1; k < labels.size(); ++k) table.labels.emplace_back(labels[k].text);
  const int n_cols = static_cast<int>(labels.size());
  if (counts.columns && *counts.columns != n_cols)
    lines.Fail(counts.columns_line, 0,
               "nColumns=" + std::to_string(*counts.columns) + " but the label row (line " +
                   std::to_string(label_line + 1) + ") has " + std::to_string(n_cols) + " columns");
  ++i;

  std::vector<double> cells;
  int n_rows = 0;
  for (; i < lines.size(); ++i) {
    const std::string_view line = lines.line(i);
    if (internal::Trim(line).empty()) continue;
    const auto tokens = internal::SplitWhitespace(line);
    if (static_cast<int>(tokens.size()) != n_cols)
      lines.Fail(i, 0,
                 "row has " + std::to_string(tokens.size()) + " columns; expected " + std::to_string(n_cols) +
                     " as in the label row (line " + std::to_string(label_line + 1) + ")");
    for (const auto& t : tokens) {
      const double v = internal::ParseNumber(lines, i, t);
      // A table is time samples of physical quantities: NaN marks a missing sample, but an
      // infinity or a magnitude beyond 1e12 is a corrupt cell (1e308 N of external load made
      // static optimisation crawl).
      if (!std::isnan(v) && !(std::abs(v) <= 1e12))
        lines.Fail(i, t.column, "value " + std::string(t.text.substr(0, 40)) + " is infinite or beyond ±1e12");
      cells.push_back(v);
    }
    // Time strictly increasing, as every reader of a motion assumes.
    if (n_rows > 0 && !(cells[cells.size() - n_cols] > cells[cells.size() - 2 * static_cast<size_t>(n_cols)]))
      lines.Fail(i, tokens[0].column,
                 "time must increase: " + std::string(tokens[0].text.substr(0, 40)) + " after " +
                     std::to_string(cells[cells.size() - 2 * static_cast<size_t>(n_cols)]));
    ++n_rows;
  }
  if (counts.rows && *counts.rows != n_rows)
    lines.Fail(counts.rows_line, 0,
               "nRows=" + std::to_string(*counts.rows) + " but the file has " + std::to_string(n_rows) +
                   " data rows (truncated?)");

  table.time.resize(n_rows);
  table.values.resize(n_rows, n_cols - 1);
  for (int r = 0; r < n_rows; ++r) {
    table.time[r] = cells[static_cast<size_t>(r) * n_cols];
    for (int c = 1; c < n_cols; ++c) table.values(r, c - 1) = cells[static_cast<size_t>(r) * n_cols + c];
  }
  return table;
}

void PrintStorageNumber(std::ostream& out, double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  out << buf;
}

}  // namespace

Table ReadStorage(const std::string& path) { return ParseStorage(TextLines(path)); }

Table ParseStorage(const std::string& name, std::string content) {
  return ParseStorage(TextLines(name, std::move(content)));
}

void WriteStorage(const std::string& path, const Table& table, int significant_digits) {
  WriteFileAtomically(path, [&](std::ostream& out) { WriteStorage(out, table, significant_digits); });
}

void WriteStorage(std::ostream& out, const Table& table, int significant_digits) {
  if (table.values.rows() != table.time.size() || table.values.cols() != static_cast<Eigen::Index>(table.labels.size()))
    throw std::invalid_argument("WriteStorage: table has " + std::to_string(table.time.size()) + " times, " +
                                std::to_string(table.labels.size()) + " labels but values are " +
                                std::to_string(table.values.rows()) + "x" + std::to_string(table.values.cols()));
  {
    out << (table.name.empty() ? "Storage" : table.name) << "\n";
    out << "version=1\n";
    out << "nRows=" << table.num_frames() << "\n";
    out << "nColumns=" << table.num_columns() + 1 << "\n";
    out << "inDegrees=" << (table.in_degrees ? "yes" : "no") << "\n";
    for (const auto& [k, v] : table.metadata) {
      if (k == "version") continue;
      if (k == "range") {
        out << "range " << v << "\n";
        continue;
      }
      out << k << "=" << v << "\n";
    }
    for (const auto& c : table.comments) out << c << "\n";
    out << "endheader\n";
    out << "time";
    for (const auto& l : table.labels) out << "\t" << l;
    out << "\n";
    for (int r = 0; r < table.num_frames(); ++r) {
      PrintStorageNumber(out, table.time[r], significant_digits);
      for (int c = 0; c < table.num_columns(); ++c) {
        out << "\t";
        PrintStorageNumber(out, table.values(r, c), significant_digits);
      }
      out << "\n";
    }
  }
}

}  // namespace base
