#include "phri/gauss/gp_regression.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace phri {

double SeKernel::operator()(const Eigen::Ref<const Eigen::RowVectorXd>& a, const Eigen::Ref<const Eigen::RowVectorXd>& b) const {
  return signal_variance * std::exp(-0.5 * (a - b).squaredNorm() / (length_scale * length_scale));
}

namespace {

Eigen::MatrixXd Gram(const Eigen::Ref<const Eigen::MatrixXd>& X, const SeKernel& k) {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd K(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    K(i, i) = k.signal_variance + k.noise_variance;
    for (Eigen::Index j = 0; j < i; ++j) K(i, j) = K(j, i) = k(X.row(i), X.row(j));
  }
  return K;
}

}  // namespace

double LogMarginalLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, const SeKernel& k,
                             Eigen::Vector3d* gradient) {
  const Eigen::Index n = X.rows();
  const Eigen::MatrixXd K = Gram(X, k);
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("GP: the kernel matrix is not positive definite");
  const Eigen::VectorXd alpha = llt.solve(y);
  const Eigen::MatrixXd L = llt.matrixL();
  const double lml = -0.5 * y.dot(alpha) - L.diagonal().array().log().sum() - 0.5 * static_cast<double>(n) * std::log(2 * M_PI);
  if (gradient) {
    // ∂K/∂log σ_f² = K_f (the SE part), ∂K/∂log ℓ = K_f ∘ r²/ℓ², ∂K/∂log σ_n² = σ_n² I.
    const Eigen::MatrixXd W = alpha * alpha.transpose() - llt.solve(Eigen::MatrixXd::Identity(n, n));
    double g_f = 0, g_l = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        const double r2 = (X.row(i) - X.row(j)).squaredNorm() / (k.length_scale * k.length_scale);
        const double kf = k.signal_variance * std::exp(-0.5 * r2);
        g_f += W(i, j) * kf;
        g_l += W(i, j) * kf * r2;
      }
    (*gradient) << 0.5 * g_f, 0.5 * g_l, 0.5 * W.trace() * k.noise_variance;
  }
  return lml;
}

GaussianProcess::GaussianProcess(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, const SeKernel& k)
    : X_(X), y_(y), kernel_(k) {
  if (X.rows() != y.size() || X.rows() < 1) throw std::invalid_argument("GP: inputs and outputs differ in number");
  const Eigen::LLT<Eigen::MatrixXd> llt(Gram(X, k));
  if (llt.info() != Eigen::Success) throw std::invalid_argument("GP: the kernel matrix is not positive definite");
  L_ = llt.matrixL();
  alpha_ = llt.solve(y);
  lml_ = -0.5 * y.dot(alpha_) - L_.diagonal().array().log().sum() - 0.5 * static_cast<double>(y.size()) * std::log(2 * M_PI);
}

GpPrediction GaussianProcess::Predict(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const {
  GpPrediction p;
  const Eigen::Index m = Xs.rows(), n = X_.rows();
  Eigen::MatrixXd Ks(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) Ks(i, j) = kernel_(X_.row(i), Xs.row(j));
  p.mean = Ks.transpose() * alpha_;                                // eq 2.16
  const Eigen::MatrixXd v = L_.triangularView<Eigen::Lower>().solve(Ks);
  p.variance = (Eigen::VectorXd::Constant(m, kernel_.signal_variance) - v.colwise().squaredNorm().transpose()).cwiseMax(0.0);  // eq 2.17
  return p;
}

GaussianProcess FitGaussianProcess(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, const SeKernel& start,
                                   const SeKernelBounds& b, int restarts) {
  const Eigen::Vector3d lo(std::log(b.signal_min), std::log(b.length_min), std::log(b.noise_min));
  const Eigen::Vector3d hi(std::log(b.signal_max), std::log(b.length_max), std::log(b.noise_max));
  auto kernel_of = [](const Eigen::Vector3d& t) { return SeKernel{std::exp(t[0]), std::exp(t[1]), std::exp(t[2])}; };
  // f(θ) = −LML, minimised by BFGS with a backtracking line search, projected onto the bounds.
  auto minimise = [&](Eigen::Vector3d t) {
    t = t.cwiseMax(lo).cwiseMin(hi);
    Eigen::Vector3d g;
    double f;
    try {
      f = -LogMarginalLikelihood(X, y, kernel_of(t), &g);
    } catch (const std::invalid_argument&) {
      return std::make_pair(std::numeric_limits<double>::infinity(), t);  // a start whose kernel matrix is singular
    }
    g = -g;
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
    for (int it = 0; it < 500; ++it) {
      // Free variables: not pressed against a bound.
      Eigen::Vector3d pg = g;
      for (int i = 0; i < 3; ++i)
        if ((t[i] <= lo[i] && g[i] > 0) || (t[i] >= hi[i] && g[i] < 0)) pg[i] = 0;
      if (pg.cwiseAbs().maxCoeff() < 1e-10) break;
      Eigen::Vector3d d = -H * pg;
      for (int i = 0; i < 3; ++i)
        if (pg[i] == 0) d[i] = 0;
      if (d.dot(pg) >= 0) {
        H.setIdentity();
        d = -pg;
      }
      double step = 1;
      Eigen::Vector3d tn, gn;
      double fn = f;
      bool ok = false;
      for (int ls = 0; ls < 60; ++ls) {
        tn = (t + step * d).cwiseMax(lo).cwiseMin(hi);
        try {
          fn = -LogMarginalLikelihood(X, y, kernel_of(tn), &gn);
        } catch (const std::invalid_argument&) {
          step *= 0.5;
          continue;
        }
        if (fn <= f + 1e-4 * pg.dot(tn - t)) {
          ok = true;
          break;
        }
        step *= 0.5;
      }
      if (!ok) break;
      gn = -gn;
      const Eigen::Vector3d s = tn - t, yv = gn - g;
      const double sy = s.dot(yv);
      if (sy > 1e-14) {  // BFGS update of the inverse Hessian
        const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
        H = (I - s * yv.transpose() / sy) * H * (I - yv * s.transpose() / sy) + s * s.transpose() / sy;
      }
      const double df = f - fn;
      t = tn;
      g = gn;
      f = fn;
      if (df < 1e-15 * std::max(1.0, std::abs(f)) && s.cwiseAbs().maxCoeff() < 1e-12) break;
    }
    return std::make_pair(f, t);
  };
  const Eigen::Vector3d t0(std::log(start.signal_variance), std::log(start.length_scale), std::log(start.noise_variance));
  auto best = minimise(t0);
  std::mt19937 rng(0);
  for (int r = 0; r < restarts; ++r) {
    Eigen::Vector3d t;
    for (int i = 0; i < 3; ++i) t[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    const auto c = minimise(t);
    if (c.first < best.first) best = c;
  }
  return GaussianProcess(X, y, kernel_of(best.second));
}

}  // namespace phri
