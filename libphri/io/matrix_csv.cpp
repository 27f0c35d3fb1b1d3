#include "phri/io/matrix_csv.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "phri/core/error.hpp"

namespace phri {

Eigen::MatrixXd ReadMatrixCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open for reading");
  std::vector<std::vector<double>> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    int col = 0;
    while (std::getline(s, cell, ',')) {
      ++col;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cell.c_str(), &end);
      while (end && (*end == ' ' || *end == '\t')) ++end;
      if (cell.empty() || end == cell.c_str() || *end != '\0' || (errno == ERANGE && std::abs(v) > 1.0))  // subnormals are fine
        throw ParseError(path, line_no, col, "'" + (cell.size() > 40 ? cell.substr(0, 40) + "…" : cell) + "' is not a number");
      // Every table these tools read holds samples (joint angles, forces, times, paths): NaN or
      // a magnitude beyond 1e12 is a corrupt cell, which the algorithms must never see (a NaN
      // in a path crashed the DTW of lwss).
      if (!(std::abs(v) <= 1e12)) throw ParseError(path, line_no, col, "'" + (cell.size() > 40 ? cell.substr(0, 40) + "…" : cell) + "' is not finite or beyond ±1e12");
      row.push_back(v);
    }
    if (!rows.empty() && row.size() != rows.front().size())
      throw ParseError(path, line_no, 0, "row has " + std::to_string(row.size()) + " values, the first row " + std::to_string(rows.front().size()));
    rows.push_back(row);
  }
  if (rows.empty()) throw ParseError(path, "no data");
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.front().size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  return m;
}

void WriteMatrixCsv(const std::string& path, const Eigen::Ref<const Eigen::MatrixXd>& m) {
  // Unique across processes and within one (std::rand() unseeded gave every process the same
  // name, and concurrent writers died on the rename).
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dest(path);
  const std::string tmp = (dest.parent_path() / ("." + dest.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                                 std::to_string(counter.fetch_add(1))))
                              .string();
  {
    std::ofstream out(tmp);
    if (!out) throw ParseError(path, "cannot open for writing");
    char buf[64];
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      for (Eigen::Index c = 0; c < m.cols(); ++c) {
        std::snprintf(buf, sizeof buf, "%.17g", m(r, c));
        out << (c ? "," : "") << buf;
      }
      out << '\n';
    }
    if (!out) {
      std::filesystem::remove(tmp);
      throw ParseError(path, "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw ParseError(path, "cannot move the finished file into place");
  }
}

}  // namespace phri
