#pragma once
/// @file
/// Longest Warping Subsequence (thesis Appendix C, eq C.1–C.2): where a path departs from a
/// learned one shows as a long horizontal or vertical run in their DTW warping path. With w
/// (n x D) and z (m x D) and L_max the longest run of path steps sharing one index,
///   LWSS(w, z) = n·L_max / (m·max(n, m)),
/// about 1/n for identical paths; and over a buffer W of A test paths against the model z_c,
///   g(W, c) = Σ_a RMSE(w_a, z_c)·LWSS(w_a, z_c),
/// with RMSE taken along the warping path.

#include <Eigen/Core>
#include <vector>

namespace phri {

struct LwssScore {
  double lwss = 0, rmse = 0, dtw_distance = 0;
  int longest_run = 0;
};

LwssScore Lwss(const Eigen::Ref<const Eigen::MatrixXd>& w, const Eigen::Ref<const Eigen::MatrixXd>& z);

/// g(W, c) for the buffered paths against one model.
double RmseLwssBuffer(const std::vector<Eigen::MatrixXd>& buffer, const Eigen::Ref<const Eigen::MatrixXd>& model);

enum class PathVerdict { kOutlier, kNovel };
/// Below the threshold the buffered input is an outlier (a local change), above it novel.
PathVerdict ClassifyBuffer(double g, double threshold);

}  // namespace phri
