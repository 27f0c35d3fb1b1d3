#include "phri/gauss/gaussian.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <random>

TEST_CASE("gaussian conditioning: selection and general forms agree with the closed form of eq 4.12") {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd X(40, 6);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    for (Eigen::Index j = 0; j < X.cols(); ++j) X(i, j) = g(rng) + (j > 0 ? 0.7 * X(i, j - 1) : 0.0);
  const phri::Gaussian prior = phri::FitGaussian(X, 1e-6);
  CHECK((prior.mean - X.colwise().mean().transpose()).norm() < 1e-15);
  const std::vector<int> obs{1, 4, 4};
  const Eigen::Vector3d values(0.3, -1.2, -1.0);
  Eigen::MatrixXd cov_sel, cov_lin;
  const Eigen::VectorXd m_sel = phri::ConditionOnObserved(prior, obs, values, 0.05, &cov_sel);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, 6);
  for (int k = 0; k < 3; ++k) H(k, obs[static_cast<size_t>(k)]) = 1;
  const Eigen::VectorXd m_lin = phri::ConditionLinear(prior, H, values, 0.05, &cov_lin);
  // eq 4.12 with an explicit inverse, as written in the thesis.
  const Eigen::MatrixXd A = 0.05 * Eigen::MatrixXd::Identity(3, 3) + H * prior.covariance * H.transpose();
  const Eigen::VectorXd m_ref = prior.mean + prior.covariance * H.transpose() * A.inverse() * (values - H * prior.mean);
  const Eigen::MatrixXd c_ref = prior.covariance - prior.covariance * H.transpose() * A.inverse() * H * prior.covariance;
  CHECK((m_sel - m_ref).norm() < 1e-12);
  CHECK((m_lin - m_ref).norm() < 1e-12);
  CHECK((cov_sel - c_ref).norm() < 1e-12);
  CHECK((cov_lin - c_ref).norm() < 1e-12);
  // A nearly noise-free observation pins the observed entry.
  const Eigen::VectorXd pinned = phri::ConditionOnObserved(prior, {2}, Eigen::VectorXd::Constant(1, 0.8), 1e-12);
  CHECK(pinned[2] == Approx(0.8).margin(1e-9));
  // Sampling: with z = 0 the mean.
  CHECK((phri::SampleGaussian(prior, Eigen::VectorXd::Zero(6)) - prior.mean).norm() < 1e-15);
}
