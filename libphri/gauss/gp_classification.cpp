#include "phri/gauss/gp_classification.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <stdexcept>

namespace phri {
namespace {

Eigen::MatrixXd Cross(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B, const ClassifierKernel& k) {
  Eigen::MatrixXd K(A.rows(), B.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < B.rows(); ++j)
      K(i, j) = k.signal_variance * std::exp(-0.5 * (A.row(i) - B.row(j)).squaredNorm() / (k.length_scale * k.length_scale));
  return K;
}

double Sigmoid(double f) { return f >= 0 ? 1 / (1 + std::exp(-f)) : std::exp(f) / (1 + std::exp(f)); }

// Nodes and weights of Gauss–Hermite quadrature (weight e^{−x²}) by Golub–Welsch: the
// eigenvalues of the Jacobi matrix with off-diagonal √(k/2).
struct GaussHermite {
  Eigen::VectorXd x, w;
  explicit GaussHermite(int n) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
    for (int k = 1; k < n; ++k) J(k, k - 1) = J(k - 1, k) = std::sqrt(k / 2.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J);
    x = es.eigenvalues();
    w = std::sqrt(M_PI) * es.eigenvectors().row(0).transpose().array().square();
  }
};

const GaussHermite& Quadrature() {
  static const GaussHermite q(64);
  return q;
}

}  // namespace

BinaryGpClassifier::BinaryGpClassifier(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXi>& labels,
                                       const ClassifierKernel& k)
    : X_(X), k_(k) {
  const Eigen::Index n = X.rows();
  if (labels.size() != n) throw std::invalid_argument("GP classifier: one label per input row");
  y_ = labels.cast<double>();
  const Eigen::MatrixXd K = Cross(X, X, k);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n), a = Eigen::VectorXd::Zero(n);
  double objective = -INFINITY;
  for (int it = 0; it < 100; ++it) {  // Alg 3.1
    pi_ = f.unaryExpr(&Sigmoid);
    const Eigen::VectorXd W = pi_.array() * (1 - pi_.array());
    sqrt_w_ = W.cwiseSqrt();
    Eigen::MatrixXd B = sqrt_w_.asDiagonal() * K * sqrt_w_.asDiagonal();
    B.diagonal().array() += 1;
    const Eigen::LLT<Eigen::MatrixXd> llt(B);
    L_ = llt.matrixL();
    const Eigen::VectorXd b = W.cwiseProduct(f) + (y_ - pi_);
    a = b - sqrt_w_.cwiseProduct(llt.solve(sqrt_w_.cwiseProduct(K * b)));
    f = K * a;
    // log p(y|f) for the logistic likelihood: Σ y f − log(1 + e^f).
    double ll = 0;
    for (Eigen::Index i = 0; i < n; ++i) ll += y_[i] * f[i] - (f[i] > 0 ? f[i] + std::log1p(std::exp(-f[i])) : std::log1p(std::exp(f[i])));
    const double obj = -0.5 * a.dot(f) + ll;
    if (std::abs(obj - objective) < 1e-10) {
      objective = obj;
      break;
    }
    objective = obj;
  }
  // State at the mode for prediction.
  pi_ = f.unaryExpr(&Sigmoid);
  sqrt_w_ = (pi_.array() * (1 - pi_.array())).sqrt();
  Eigen::MatrixXd B = sqrt_w_.asDiagonal() * K * sqrt_w_.asDiagonal();
  B.diagonal().array() += 1;
  L_ = Eigen::LLT<Eigen::MatrixXd>(B).matrixL();
  lml_ = objective - L_.diagonal().array().log().sum();
}

void BinaryGpClassifier::Latent(const Eigen::Ref<const Eigen::MatrixXd>& Xs, Eigen::VectorXd& mean, Eigen::VectorXd& var) const {
  const Eigen::MatrixXd Ks = Cross(X_, Xs, k_);
  mean = Ks.transpose() * (y_ - pi_);
  const Eigen::MatrixXd v = L_.triangularView<Eigen::Lower>().solve(sqrt_w_.asDiagonal() * Ks);
  var = (Eigen::VectorXd::Constant(Xs.rows(), k_.signal_variance) - v.colwise().squaredNorm().transpose()).cwiseMax(0.0);
}

Eigen::VectorXd BinaryGpClassifier::Probability(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const {
  Eigen::VectorXd m, v;
  Latent(Xs, m, v);
  const GaussHermite& q = Quadrature();
  Eigen::VectorXd p(Xs.rows());
  for (Eigen::Index i = 0; i < Xs.rows(); ++i) {
    double s = 0;  // ∫ σ(f) N(f|m, v) df = (1/√π) Σ w_k σ(m + √(2v) x_k)
    for (Eigen::Index k = 0; k < q.x.size(); ++k) s += q.w[k] * Sigmoid(m[i] + std::sqrt(2 * v[i]) * q.x[k]);
    p[i] = s / std::sqrt(M_PI);
  }
  return p;
}

GpClassifier::GpClassifier(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXi>& labels, const ClassifierKernel& k) {
  const int C = labels.maxCoeff() + 1;
  if (C < 2 || labels.minCoeff() < 0) throw std::invalid_argument("GP classifier: labels must be 0 … C−1 with C ≥ 2");
  for (int c = 0; c < C; ++c) models_.emplace_back(X, (labels.array() == c).cast<int>().matrix(), k);
}

Eigen::MatrixXd GpClassifier::ProbabilityOneVsRest(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const {
  Eigen::MatrixXd P(Xs.rows(), num_classes());
  for (int c = 0; c < num_classes(); ++c) P.col(c) = models_[static_cast<size_t>(c)].Probability(Xs);
  return P.array().colwise() / P.rowwise().sum().array();
}

Eigen::MatrixXd GpClassifier::ProbabilitySoftmax(const Eigen::Ref<const Eigen::MatrixXd>& Xs, int samples, unsigned seed) const {
  const int C = num_classes();
  Eigen::MatrixXd mean(Xs.rows(), C), sd(Xs.rows(), C);
  for (int c = 0; c < C; ++c) {
    Eigen::VectorXd m, v;
    models_[static_cast<size_t>(c)].Latent(Xs, m, v);
    mean.col(c) = m;
    sd.col(c) = v.cwiseSqrt();
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(Xs.rows(), C);
  Eigen::VectorXd f(C);
  for (Eigen::Index i = 0; i < Xs.rows(); ++i)
    for (int s = 0; s < samples; ++s) {
      for (int c = 0; c < C; ++c) f[c] = mean(i, c) + sd(i, c) * g(rng);
      const Eigen::VectorXd e = (f.array() - f.maxCoeff()).exp();
      P.row(i) += (e / e.sum()).transpose();
    }
  return P / samples;
}

}  // namespace phri
