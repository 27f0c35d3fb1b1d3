#include "joint_table.hpp"

#include "base/core/error.hpp"
#include "base/io/csv_file.hpp"
#include "base/io/storage_file.hpp"

namespace phri_robot {

bool IsStorage(const std::string& path) {
  auto ends = [&](const char* ext) {
    const std::string e(ext);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".sto") || ends(".mot");
}

Samples ReadColumns(const std::string& path, const std::vector<std::string>& names) {
  Samples s;
  s.file = path;
  s.timed = IsStorage(path);
  std::vector<int> cols;
  if (s.timed) {
    const base::Table t = base::ReadStorage(path);
    for (const auto& n : names) {
      const int c = t.FindColumn(n);
      if (c < 0) throw base::ParseError(path, 0, 0, "no column '" + n + "'");
      cols.push_back(c);
    }
    s.keys = t.time;
    s.values.resize(t.num_frames(), static_cast<Eigen::Index>(cols.size()));
    for (size_t k = 0; k < cols.size(); ++k) s.values.col(static_cast<Eigen::Index>(k)) = t.values.col(cols[k]);
  } else {
    const base::CsvTable t = base::ReadCsv(path);
    for (const auto& n : names) {
      const int c = t.FindColumn(n);
      if (c < 0) throw base::ParseError(path, 1, 0, "no column '" + n + "'");
      cols.push_back(c);
    }
    const int id = t.FindColumn("id");
    s.keys = id >= 0 ? Eigen::VectorXd(t.values.col(id)) : Eigen::VectorXd::LinSpaced(t.values.rows(), 0, t.values.rows() - 1);
    s.values.resize(t.values.rows(), static_cast<Eigen::Index>(cols.size()));
    for (size_t k = 0; k < cols.size(); ++k) s.values.col(static_cast<Eigen::Index>(k)) = t.values.col(cols[k]);
  }
  return s;
}

Samples ReadJointColumns(const std::string& path, const phri::RobotModel& model, const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& j : model.joints) names.push_back(prefix + j.name);
  return ReadColumns(path, names);
}

void WriteSamples(const std::string& path, const Samples& like, const std::vector<std::string>& labels, const Eigen::MatrixXd& values,
                  const std::string& table_name) {
  if (IsStorage(path)) {
    base::Table t;
    t.name = table_name;
    t.labels = labels;
    t.time = like.timed ? like.keys : Eigen::VectorXd::LinSpaced(values.rows(), 0, values.rows() - 1);
    t.values = values;
    base::WriteStorage(path, t);
    return;
  }
  base::CsvTable t;
  t.labels.push_back(like.timed ? "time" : "id");
  for (const auto& l : labels) t.labels.push_back(l);
  t.values.resize(values.rows(), values.cols() + 1);
  t.values.col(0) = like.keys;
  t.values.rightCols(values.cols()) = values;
  base::WriteCsv(path, t);
}

void RequireIncreasingTime(const Samples& s) {
  for (Eigen::Index k = 1; k < s.keys.size(); ++k)
    if (!(s.keys[k] > s.keys[k - 1]))
      throw base::ParseError(s.file, 0, 0,
                            "time must increase strictly: row " + std::to_string(k + 1) + " has time " + std::to_string(s.keys[k]) +
                                " after " + std::to_string(s.keys[k - 1]));
  if (s.keys.size() < 2) throw base::ParseError(s.file, "needs at least 2 samples");
}

}  // namespace phri_robot
