#include "phri/assess/lwss.hpp"

#include <algorithm>
#include <cmath>

#include "phri/align/dtw.hpp"

namespace phri {

LwssScore Lwss(const Eigen::Ref<const Eigen::MatrixXd>& w_in, const Eigen::Ref<const Eigen::MatrixXd>& z_in, const LwssOptions& o) {
  const Eigen::MatrixXd w = o.z_normalise ? ZNormalise(w_in) : Eigen::MatrixXd(w_in), z = o.z_normalise ? ZNormalise(z_in) : Eigen::MatrixXd(z_in);
  const DtwResult d = Dtw(w, z);
  LwssScore s;
  s.dtw_distance = d.distance;
  // Longest run of consecutive path steps that keep i (vertical) or j (horizontal) fixed.
  int run_i = 1, run_j = 1;
  s.longest_run = 1;
  double sq = 0;
  for (size_t k = 0; k < d.path.size(); ++k) {
    const auto [i, j] = d.path[k];
    sq += (w.row(i) - z.row(j)).squaredNorm();
    if (k == 0) continue;
    run_i = d.path[k - 1].first == i ? run_i + 1 : 1;
    run_j = d.path[k - 1].second == j ? run_j + 1 : 1;
    s.longest_run = std::max({s.longest_run, run_i, run_j});
  }
  s.rmse = std::sqrt(sq / static_cast<double>(d.path.size()));
  const double n = static_cast<double>(w.rows()), m = static_cast<double>(z.rows());
  s.lwss = n * s.longest_run / (m * std::max(n, m));
  return s;
}

double RmseLwssBuffer(const std::vector<Eigen::MatrixXd>& buffer, const Eigen::Ref<const Eigen::MatrixXd>& model, const LwssOptions& o) {
  double g = 0;
  for (const Eigen::MatrixXd& w : buffer) {
    const LwssScore s = Lwss(w, model, o);
    g += s.rmse * s.lwss;
  }
  return g;
}

PathVerdict ClassifyBuffer(double g, double threshold) { return g < threshold ? PathVerdict::kOutlier : PathVerdict::kNovel; }

}  // namespace phri
