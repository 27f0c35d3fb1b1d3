#pragma once
/// @file
/// The statistics of the grip-strength analysis (docs/requirements.md §7, thesis §5.4.1): Pearson and
/// Spearman correlation with two-sided p-values, and one-way ANOVA.

#include <Eigen/Core>
#include <vector>

namespace base {

/// The middle value (the mean of the two middle ones for an even count); NaN when empty.
double Median(std::vector<double> values);

struct Correlation {
  double r = 0;  ///< Pearson r or Spearman ρ
  double p = 1;  ///< two-sided, from t = r √((n − 2)/(1 − r²)) with n − 2 degrees of freedom
};

/// Throws std::invalid_argument for fewer than 3 pairs, unequal lengths or a constant input.
Correlation Pearson(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y);

/// Pearson correlation of the ranks, tied values sharing their average rank.
Correlation Spearman(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y);

/// 1-based ranks, ties averaged.
Eigen::VectorXd Ranks(const Eigen::Ref<const Eigen::VectorXd>& x);

struct Anova {
  double F = 0, p = 1;
  int df_between = 0, df_within = 0;
};

/// One-way ANOVA of k ≥ 2 groups: F = (SS_between/(k − 1)) / (SS_within/(N − k)). With no
/// variance within the groups (SciPy's f_oneway): F = ∞, p = 0 if the means differ, else NaN.
Anova OneWayAnova(const std::vector<Eigen::VectorXd>& groups);

}  // namespace base
