#pragma once
/// @file
/// Longest Warping Subsequence (thesis Appendix C, eq C.1–C.2): where a path departs from a
/// learned one shows as a long horizontal or vertical run in their DTW warping path. With w
/// (n x D) and z (m x D) and L_max the longest run of path steps sharing one index,
///   LWSS(w, z) = n·L_max / (m·max(n, m)),
/// about 1/n for identical paths; and over a buffer W of A test paths against the model z_c,
///   g(W, c) = Σ_a RMSE(w_a, z_c)·LWSS(w_a, z_c),
/// with RMSE taken along the warping path. By default both paths are first z-normalised per
/// dimension (each its own mean and standard deviation), as the multi-dimensional DTW it rests
/// on recommends and Appendix C found decisive: the scores become size-invariant (a path drawn
/// larger or offset scores as its shape does).

#include <Eigen/Core>
#include <vector>

namespace phri {

struct LwssScore {
  double lwss = 0, rmse = 0, dtw_distance = 0;
  int longest_run = 0;
};

struct LwssOptions {
  bool z_normalise = true;  ///< phri::ZNormalise (align/dtw.hpp) each path first; false: the raw coordinates (RMSE in the paths' units)
};

LwssScore Lwss(const Eigen::Ref<const Eigen::MatrixXd>& w, const Eigen::Ref<const Eigen::MatrixXd>& z, const LwssOptions& options = {});

/// g(W, c) for the buffered paths against one model.
double RmseLwssBuffer(const std::vector<Eigen::MatrixXd>& buffer, const Eigen::Ref<const Eigen::MatrixXd>& model, const LwssOptions& options = {});

enum class PathVerdict { kOutlier, kNovel };
/// Below the threshold the buffered input is an outlier (a local change), above it novel.
PathVerdict ClassifyBuffer(double g, double threshold);

}  // namespace phri
