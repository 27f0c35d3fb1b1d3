#include "phri/gauss/gaussian.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <string>

namespace phri {

Gaussian FitGaussian(const Eigen::Ref<const Eigen::MatrixXd>& X, double ridge) {
  if (X.rows() < 1) throw std::invalid_argument("Gaussian: needs at least one sample");
  Gaussian g;
  g.mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd D = X.rowwise() - g.mean.transpose();
  g.covariance = D.transpose() * D / static_cast<double>(X.rows());
  g.covariance.diagonal().array() += ridge;
  return g;
}

Eigen::VectorXd ConditionOnObserved(const Gaussian& prior, const std::vector<int>& obs, const Eigen::Ref<const Eigen::VectorXd>& values,
                                    double noise_variance, Eigen::MatrixXd* covariance) {
  const Eigen::Index p = prior.mean.size(), v = static_cast<Eigen::Index>(obs.size());
  if (values.size() != v) throw std::invalid_argument("conditioning: one value per observed index");
  if (!(noise_variance > 0)) throw std::invalid_argument("conditioning: the observation variance must be positive");
  // Σ Ωᵀ (p x v) and A = σ²I + Ω Σ Ωᵀ (v x v), by selection.
  Eigen::MatrixXd SO(p, v);
  Eigen::VectorXd innovation(v);
  for (Eigen::Index k = 0; k < v; ++k) {
    const int i = obs[static_cast<size_t>(k)];
    if (i < 0 || i >= p) throw std::invalid_argument("conditioning: observed index " + std::to_string(i) + " out of range");
    SO.col(k) = prior.covariance.col(i);
    innovation[k] = values[k] - prior.mean[i];
  }
  Eigen::MatrixXd A(v, v);
  for (Eigen::Index k = 0; k < v; ++k) A.col(k) = SO.row(obs[static_cast<size_t>(k)]).transpose();
  A.diagonal().array() += noise_variance;
  const Eigen::LLT<Eigen::MatrixXd> llt(A);
  if (llt.info() != Eigen::Success) throw std::runtime_error("conditioning: A is not positive definite");
  const Eigen::VectorXd mean = prior.mean + SO * llt.solve(innovation);  // eq 4.12
  if (covariance) *covariance = prior.covariance - SO * llt.solve(SO.transpose());
  return mean;
}

Eigen::VectorXd ConditionLinear(const Gaussian& prior, const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& values,
                                double noise_variance, Eigen::MatrixXd* covariance) {
  if (H.cols() != prior.mean.size() || H.rows() != values.size()) throw std::invalid_argument("conditioning: H must be v x p with v values");
  if (!(noise_variance > 0)) throw std::invalid_argument("conditioning: the observation variance must be positive");
  const Eigen::MatrixXd SH = prior.covariance * H.transpose();  // Σ Hᵀ
  Eigen::MatrixXd A = H * SH;
  A.diagonal().array() += noise_variance;
  const Eigen::LLT<Eigen::MatrixXd> llt(A);
  if (llt.info() != Eigen::Success) throw std::runtime_error("conditioning: A is not positive definite");
  const Eigen::VectorXd mean = prior.mean + SH * llt.solve(values - H * prior.mean);
  if (covariance) *covariance = prior.covariance - SH * llt.solve(SH.transpose());
  return mean;
}

Eigen::VectorXd SampleGaussian(const Gaussian& g, const Eigen::Ref<const Eigen::VectorXd>& z) {
  Eigen::MatrixXd S = g.covariance;
  Eigen::LLT<Eigen::MatrixXd> llt(S);
  double jitter = 1e-12 * std::max(1.0, S.diagonal().maxCoeff());
  while (llt.info() != Eigen::Success && jitter < 1) {
    S.diagonal().array() += jitter;
    llt.compute(S);
    jitter *= 10;
  }
  if (llt.info() != Eigen::Success) throw std::runtime_error("sampling: the covariance is not positive semi-definite");
  return g.mean + llt.matrixL() * z;
}

}  // namespace phri
