#pragma once
/// @file
/// Multi-dimensional (dependent) dynamic time warping (Sakoe & Chiba 1978; thesis §2.3.3,
/// eq 4.7): one warping path for all DoF, local cost the squared Euclidean distance between
/// samples, D(i, j) = c(i, j) + min(D(i−1, j−1), D(i−1, j), D(i, j−1)), distance √D(n, m).
/// Optionally each DoF z-normalised first. The open-end variant aligns a partial observation
/// with the start of a reference and gives, for each observed sample, the reference index it
/// matches — the phase index vector ρ of pHRIP.

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace phri {

struct DtwResult {
  double distance = 0;
  std::vector<std::pair<int, int>> path;  ///< (i, j) from (0, 0) to the end, monotone
};

/// a: n x d, b: m x d. Throws std::invalid_argument for empty inputs or different d.
DtwResult Dtw(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b, bool z_normalise = false);

/// Open end: the path ends at (n−1, j*) with j* = argmin_j D(n−1, j). Returns ρ (size n): for
/// each observed sample the last reference index matched to it, and the matched length j* + 1.
std::vector<int> OpenEndAlignment(const Eigen::Ref<const Eigen::MatrixXd>& partial, const Eigen::Ref<const Eigen::MatrixXd>& reference,
                                  bool z_normalise = false, double* distance = nullptr);

/// Each column scaled to zero mean and unit standard deviation (constant columns centred only).
Eigen::MatrixXd ZNormalise(const Eigen::Ref<const Eigen::MatrixXd>& x);

}  // namespace phri
