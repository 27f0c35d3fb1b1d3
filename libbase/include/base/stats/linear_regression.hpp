#pragma once
/// @file
/// Ordinary least-squares linear models over terms of the predictors (the intercept, main
/// effects x_j and products x_j·x_k), and stepwise selection of terms by F-test p-values with
/// MATLAB stepwiselm's defaults (thesis §5.4.2): start from the constant model, terms up to
/// pairwise interactions, enter at p < 0.05, remove at p > 0.10, interactions only with both of
/// their main effects present.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace base {

/// A term: the predictors multiplied together; empty is the intercept.
using Term = std::vector<int>;

struct LinearModel {
  std::vector<Term> terms;
  Eigen::VectorXd coefficients, standard_errors, t, p;  ///< per term; p two-sided
  double sse = 0, rmse = 0, r2 = 0, adjusted_r2 = 0;
  int dfe = 0;  ///< residual degrees of freedom n − number of terms
};

/// OLS fit by a column-pivoted QR of the design matrix. Throws std::invalid_argument if there
/// are no more observations than terms or the design is rank deficient.
LinearModel FitLinearModel(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y,
                           const std::vector<Term>& terms);

struct StepwiseOptions {
  double p_enter = 0.05, p_remove = 0.10;
  bool interactions = true;  ///< upper model: pairwise interactions (MATLAB's default), else linear
  int max_steps = 1000;
};

struct StepwiseResult {
  LinearModel model;
  std::vector<std::string> steps;  ///< "add x1 (p = …)", "remove x1:x2 (p = …)"
};

/// Names used in `steps`: x1, x2, … (1-based) and x1:x2.
StepwiseResult StepwiseLinearModel(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y,
                                   const StepwiseOptions& options = {});

std::string TermName(const Term& t);

}  // namespace base
