#pragma once
/// @file
/// Multivariate Gaussians over parameter vectors and their conditioning on noisy observations
/// of some of the parameters — the inference of Interaction Primitives and pHRIP (thesis
/// eq 4.4–4.12). The observation matrix Ω of eq 4.9–4.10 has a single 1 per row, so it is kept
/// as the list of observed parameter indices and never formed; A = σ²I + Ω Σ Ωᵀ is factorised
/// (Cholesky), never inverted.

#include <Eigen/Core>
#include <vector>

namespace phri {

struct Gaussian {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

/// eq 4.5–4.6 from K samples (rows of `samples`, K x p), normalised by K, plus `ridge`·I
/// (ridge > 0 keeps Σ invertible when there are fewer samples than parameters).
Gaussian FitGaussian(const Eigen::Ref<const Eigen::MatrixXd>& samples, double ridge = 0.0);

/// p(θ | χ) for χ_k = θ[observed[k]] + ε_k, ε ~ N(0, σ²) (eq 4.11–4.12): the posterior mean,
/// and the covariance when `covariance` is non-null. Repeated indices are allowed.
Eigen::VectorXd ConditionOnObserved(const Gaussian& prior, const std::vector<int>& observed, const Eigen::Ref<const Eigen::VectorXd>& values,
                                    double noise_variance, Eigen::MatrixXd* covariance = nullptr);

/// p(θ | χ) for a general linear observation χ = H θ + ε (H: v x p): mean and, optionally,
/// covariance, with A = σ²I + H Σ Hᵀ factorised by Cholesky.
Eigen::VectorXd ConditionLinear(const Gaussian& prior, const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& values,
                                double noise_variance, Eigen::MatrixXd* covariance = nullptr);

/// One draw from N(mean, covariance) given standard normal deviates z (size p), via the
/// Cholesky factor (with a tiny jitter when the covariance is only semi-definite).
Eigen::VectorXd SampleGaussian(const Gaussian& g, const Eigen::Ref<const Eigen::VectorXd>& z);

}  // namespace phri
