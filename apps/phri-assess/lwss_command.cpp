// phri-assess lwss: LWSS and RMSE of test paths against a model path, and the buffer score g.

#include "base/core/error.hpp"
#include "base/io/csv_file.hpp"
#include "commands.hpp"
#include "phri/assess/lwss.hpp"
#include "phri/io/matrix_csv.hpp"

namespace phri_assess {

std::string RunLwss(const Inputs& in) {
  const Eigen::MatrixXd z = phri::ReadMatrixCsv(in.model);
  std::vector<std::vector<double>> rows;
  std::vector<Eigen::MatrixXd> buffer;
  phri::LwssOptions options;
  options.z_normalise = !in.raw;
  for (size_t i = 0; i < in.paths.size(); ++i) {
    buffer.push_back(phri::ReadMatrixCsv(in.paths[i]));
    if (buffer.back().cols() != z.cols()) throw base::ParseError(in.paths[i], "has another number of columns than the model " + in.model);
    const phri::LwssScore s = phri::Lwss(buffer.back(), z, options);
    rows.push_back({double(i), s.lwss, s.rmse, s.dtw_distance, double(s.longest_run)});
  }
  base::WriteCsv(in.output, base::CsvTableFromRows({"path", "lwss", "rmse", "dtw_distance", "longest_run"}, rows));
  const double g = phri::RmseLwssBuffer(buffer, z, options);
  std::string verdict;
  if (in.threshold >= 0) verdict = phri::ClassifyBuffer(g, in.threshold) == phri::PathVerdict::kOutlier ? ": outlier" : ": novel";
  return "g(W) = " + std::to_string(g) + " over " + std::to_string(in.paths.size()) + " paths" + verdict;
}

}  // namespace phri_assess
