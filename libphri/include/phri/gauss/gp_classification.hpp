#pragma once
/// @file
/// Gaussian process classification by the Laplace approximation (Rasmussen & Williams 2006,
/// Alg 3.1–3.2; thesis §2.2.4.4) with a logistic likelihood and the kernel σ_f² exp(−r²/2ℓ²):
/// binary models, multi-class as one-vs-rest. Class probabilities either as one-vs-rest
/// probabilities normalised to sum to 1 (what scikit-learn reports) or, as the thesis does, by
/// Monte Carlo averaging of the softmax over samples of the classes' latent posteriors.

#include <Eigen/Core>
#include <vector>

namespace phri {

struct ClassifierKernel {
  double signal_variance = 1;
  double length_scale = 1;
};

class BinaryGpClassifier {
 public:
  /// labels: 0/1 per row of X. Newton iterations to the posterior mode (tolerance 1e-10 on the
  /// objective, at most 100).
  BinaryGpClassifier(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXi>& labels, const ClassifierKernel& k);

  /// Latent mean and variance at the rows of Xs (Alg 3.2 lines 4–6).
  void Latent(const Eigen::Ref<const Eigen::MatrixXd>& Xs, Eigen::VectorXd& mean, Eigen::VectorXd& variance) const;
  /// P(y = 1 | x*) = ∫ σ(f) N(f | mean, variance) df, by 64-point Gauss–Hermite quadrature.
  Eigen::VectorXd Probability(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const;
  double log_marginal_likelihood() const { return lml_; }

 private:
  Eigen::MatrixXd X_, L_;
  Eigen::VectorXd y_, pi_, sqrt_w_;
  ClassifierKernel k_;
  double lml_ = 0;
};

class GpClassifier {
 public:
  /// labels 0 … C−1 (C ≥ 2).
  GpClassifier(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXi>& labels, const ClassifierKernel& k);
  int num_classes() const { return static_cast<int>(models_.size()); }
  /// Rows of Xs x classes; one-vs-rest probabilities normalised per row.
  Eigen::MatrixXd ProbabilityOneVsRest(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const;
  /// Rows of Xs x classes; the mean softmax of `samples` draws of the latent functions (fixed seed).
  Eigen::MatrixXd ProbabilitySoftmax(const Eigen::Ref<const Eigen::MatrixXd>& Xs, int samples = 2000, unsigned seed = 1) const;

 private:
  std::vector<BinaryGpClassifier> models_;
};

}  // namespace phri
