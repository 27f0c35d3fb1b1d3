#pragma once
/// @file
/// Fitts' law (thesis eq 2.1, §4.1): movement time MT = a + b·I_d with the index of difficulty
/// I_d = log2(2D/W), fitted per participant by least squares; R², the slope's two-sided p-value
/// (t = r√((n−2)/(1−r²)), n − 2 DoF), its standard error, and per index of difficulty a
/// one-sample t-test of the observed movement times against the fitted line.

#include <Eigen/Core>
#include <vector>

namespace phri {

double IndexOfDifficulty(double distance, double width);

struct FittsFit {
  double a = 0, b = 0, r2 = 0, p_slope = 1, stderr_b = 0;
  int n = 0;
};

/// Throws std::invalid_argument with fewer than 3 trials or no spread in I_d.
FittsFit FitFittsLaw(const Eigen::Ref<const Eigen::VectorXd>& index_of_difficulty, const Eigen::Ref<const Eigen::VectorXd>& movement_time);

struct OneSampleTTest {
  double t = 0, p = 1;
  int n = 0;
};

/// t = (mean − μ)/(s/√n), two-sided with n − 1 DoF (needs n ≥ 2).
OneSampleTTest TTestOneSample(const Eigen::Ref<const Eigen::VectorXd>& x, double mu);

struct FittsConditionTest {
  double index_of_difficulty = 0, predicted = 0, observed_mean = 0;
  OneSampleTTest test;
};

/// The per-I_d tests of one participant's trials against `fit` (conditions in increasing I_d).
std::vector<FittsConditionTest> TestFittsConditions(const FittsFit& fit, const Eigen::Ref<const Eigen::VectorXd>& index_of_difficulty,
                                                    const Eigen::Ref<const Eigen::VectorXd>& movement_time);

}  // namespace phri
