#pragma once
/// @file
/// Gaussian process regression (thesis eq 2.13–2.17; Rasmussen & Williams 2006, Alg 2.1) with
/// the squared-exponential kernel plus white noise,
///   k(x, x') = σ_f² exp(−|x − x'|² / (2ℓ²)) + σ_n² δ(x, x'),
/// one output per model (fit one model per output dimension), hyper-parameters by maximising the
/// log marginal likelihood
///   log p(y|X) = −½ yᵀ K⁻¹ y − Σ log L_ii − (n/2) log 2π,   K = L Lᵀ,
/// with its analytic gradient ½ tr((ααᵀ − K⁻¹) ∂K/∂θ) in log-parameters.

#include <Eigen/Core>
#include <vector>

namespace phri {

struct SeKernel {
  double signal_variance = 1;  ///< σ_f²
  double length_scale = 1;     ///< ℓ (shared by all input dimensions)
  double noise_variance = 0.1; ///< σ_n²
  double operator()(const Eigen::Ref<const Eigen::RowVectorXd>& a, const Eigen::Ref<const Eigen::RowVectorXd>& b) const;
};

struct GpPrediction {
  Eigen::VectorXd mean, variance;  ///< variance of the latent function (add noise_variance for y)
};

class GaussianProcess {
 public:
  /// X: n x d inputs, y: n outputs. Throws std::invalid_argument on size mismatch or a kernel
  /// matrix that is not positive definite.
  GaussianProcess(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, const SeKernel& kernel);

  const SeKernel& kernel() const { return kernel_; }
  double log_marginal_likelihood() const { return lml_; }
  /// Mean and latent variance at the rows of Xs.
  GpPrediction Predict(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const;
  int num_samples() const { return static_cast<int>(y_.size()); }

 private:
  Eigen::MatrixXd X_, L_;
  Eigen::VectorXd y_, alpha_;
  SeKernel kernel_;
  double lml_ = 0;
};

/// Bounds on the hyper-parameters (inclusive), in their natural units.
struct SeKernelBounds {
  double signal_min = 1e-3, signal_max = 1e3, length_min = 1e-2, length_max = 1e2, noise_min = 1e-6, noise_max = 1e1;
};

/// Maximises the log marginal likelihood from `start` and from `restarts` log-uniform random
/// starts inside the bounds (fixed seed), by projected BFGS on the log-parameters; returns the
/// best model.
GaussianProcess FitGaussianProcess(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, const SeKernel& start,
                                   const SeKernelBounds& bounds = {}, int restarts = 5);

/// Log marginal likelihood and its gradient with respect to (log σ_f², log ℓ, log σ_n²).
double LogMarginalLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, const SeKernel& k,
                             Eigen::Vector3d* gradient = nullptr);

}  // namespace phri
