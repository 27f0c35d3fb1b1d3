#pragma once
/// @file
/// The Wilcoxon signed-rank test for paired samples (Wilcoxon 1945), as SciPy's
/// `scipy.stats.wilcoxon(x, y)` computes it with its defaults: zero differences dropped
/// ("wilcox"), ranks of |d| averaged over ties, statistic T = min(W+, W−). The two-sided p-value
/// is exact (the null distribution of W+ by counting subsets of ranks 1..n) when n ≤ 50 and no
/// ties remain, otherwise from the normal approximation with the tie correction of the
/// variance, σ² = n(n+1)(2n+1)/24 − Σ(t³ − t)/48, and no continuity correction.

#include <Eigen/Core>

namespace phri {

struct WilcoxonResult {
  double statistic = 0;  ///< min(W+, W−)
  double p_value = 1;    ///< two-sided
  int n = 0;             ///< pairs with a non-zero difference
  bool exact = false;
};

/// Throws std::invalid_argument for samples of different sizes.
WilcoxonResult WilcoxonSignedRank(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y);

}  // namespace phri
