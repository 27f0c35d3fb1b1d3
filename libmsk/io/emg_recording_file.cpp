#include "msk/io/emg_recording_file.hpp"

#include <cmath>
#include <filesystem>

#include "msk/core/error.hpp"
#include "msk/io/storage_file.hpp"

namespace msk {

EmgRecording ReadEmgRecording(const std::string& path, const std::vector<std::string>& channels) {
  EmgRecording r;
  r.file = path;
  r.stem = std::filesystem::path(path).stem().string();
  const std::string ext = std::filesystem::path(path).extension().string();
  std::vector<std::string> labels;
  Eigen::MatrixXd values;
  if (ext == ".sto" || ext == ".mot") {
    const Table t = ReadStorage(path);
    r.time = t.time;
    labels = t.labels;
    values = t.values;
  } else {
    const CsvTable t = ReadCsv(path);
    int tc = t.FindColumn("time");
    if (tc < 0) tc = t.FindColumn("t");
    if (tc < 0) throw ParseError(path, 1, 0, "no time column ('time' or 't')");
    r.time = t.values.col(tc);
    values.resize(t.values.rows(), t.values.cols() - 1);
    for (int c = 0, k = 0; c < static_cast<int>(t.labels.size()); ++c) {
      if (c == tc) continue;
      labels.push_back(t.labels[c]);
      values.col(k++) = t.values.col(c);
    }
  }
  const Eigen::Index n = r.time.size();
  if (n < 2) throw ParseError(path, "needs at least 2 samples");
  // The header is line 1 of a CSV; data row k is line k + 2 there (reported as "row").
  for (Eigen::Index k = 1; k < n; ++k)
    if (!(r.time[k] > r.time[k - 1]))
      throw ParseError(path, 0, 0, "time must increase: sample " + std::to_string(k + 1) + " (t = " + std::to_string(r.time[k]) +
                                            ") does not come after t = " + std::to_string(r.time[k - 1]));
  const double dt = (r.time[n - 1] - r.time[0]) / static_cast<double>(n - 1);
  for (Eigen::Index k = 1; k < n; ++k)
    if (std::abs(r.time[k] - r.time[k - 1] - dt) > 1e-3 * dt)
      throw ParseError(path, 0, 0, "time is not uniformly sampled: step " + std::to_string(r.time[k] - r.time[k - 1]) + " s at sample " +
                                            std::to_string(k + 1) + ", mean step " + std::to_string(dt) + " s");
  r.fs = 1.0 / dt;
  if (std::abs(r.fs - std::round(r.fs)) < 1e-6 * r.fs) r.fs = std::round(r.fs);
  std::vector<int> cols;
  if (channels.empty()) {
    for (int c = 0; c < static_cast<int>(labels.size()); ++c) cols.push_back(c);
  } else {
    for (const std::string& ch : channels) {
      int found = -1;
      for (int c = 0; c < static_cast<int>(labels.size()); ++c)
        if (labels[c] == ch) found = c;
      if (found < 0) {
        std::string have;
        for (const auto& l : labels) have += (have.empty() ? "" : ", ") + l;
        throw ParseError(path, 1, 0, "no channel '" + ch + "' (channels: " + have + ")");
      }
      cols.push_back(found);
    }
  }
  if (cols.empty()) throw ParseError(path, "no channels besides time");
  r.values.resize(n, static_cast<Eigen::Index>(cols.size()));
  for (size_t k = 0; k < cols.size(); ++k) {
    r.channels.push_back(labels[cols[k]]);
    r.values.col(static_cast<Eigen::Index>(k)) = values.col(cols[k]);
  }
  return r;
}

CsvTable CsvColumns(const std::vector<std::string>& labels, const std::vector<Eigen::VectorXd>& columns) {
  CsvTable t;
  t.labels = labels;
  const Eigen::Index rows = columns.empty() ? 0 : columns[0].size();
  t.values.resize(rows, static_cast<Eigen::Index>(columns.size()));
  for (size_t c = 0; c < columns.size(); ++c) t.values.col(static_cast<Eigen::Index>(c)) = columns[c];
  return t;
}

std::string StemPath(const std::string& dir, const std::string& stem, const std::string& suffix) {
  return (std::filesystem::path(dir) / (stem + suffix)).string();
}

}  // namespace msk
