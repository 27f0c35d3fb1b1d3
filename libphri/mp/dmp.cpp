#include "phri/mp/dmp.hpp"

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>
#include <string>

namespace phri {
namespace {

// Forward difference times the rate, the last row repeated (the reference code's rule).
Eigen::MatrixXd ForwardDifference(const Eigen::Ref<const Eigen::MatrixXd>& y, double rate) {
  const Eigen::Index n = y.rows();
  Eigen::MatrixXd d(n, y.cols());
  for (Eigen::Index i = 0; i + 1 < n; ++i) d.row(i) = (y.row(i + 1) - y.row(i)) * rate;
  d.row(n - 1) = d.row(n - 2);
  return d;
}

}  // namespace

double LaiTau(int n) {
  const double N = static_cast<double>(n);
  return 2.22 * std::exp(-0.01292 * N) + 0.4684 * std::exp(-0.001595 * N);
}

Eigen::VectorXd DmpPhase(int n, double alpha, double tau, double dt) {
  Eigen::VectorXd x(n);
  x[0] = 1;
  for (int i = 0; i + 1 < n; ++i) x[i + 1] = x[i] + dt * (-alpha * tau * x[i]);
  return x;
}

void DmpBasis(int M, double alpha, double width, Eigen::VectorXd& c, Eigen::VectorXd& h) {
  if (M < 2) throw std::invalid_argument("DMP: needs at least 2 basis functions");
  c.resize(M);
  h.resize(M);
  const double step = 1.0 / (M - 1);
  for (int j = 0; j < M; ++j) c[j] = std::exp(-alpha * (j + 1 == M ? 1.0 : j * step));
  for (int j = 0; j + 1 < M; ++j) {
    const double s = width * (c[j + 1] - c[j]);
    h[j] = 1 / (s * s);
  }
  h[M - 1] = h[M - 2];
}

Eigen::MatrixXd DmpActivations(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& c,
                               const Eigen::Ref<const Eigen::VectorXd>& h) {
  Eigen::MatrixXd psi(x.size(), c.size());
  for (Eigen::Index i = 0; i < x.size(); ++i)
    for (Eigen::Index j = 0; j < c.size(); ++j) psi(i, j) = std::exp(-0.5 * h[j] * (x[i] - c[j]) * (x[i] - c[j]));
  return psi;
}

DmpLearned LearnDmp(const Eigen::Ref<const Eigen::MatrixXd>& y, const DmpParameters& p, DmpLearner learner) {
  const Eigen::Index n = y.rows(), d = y.cols();
  if (n < 3) throw std::invalid_argument("DMP: a demonstration needs at least 3 samples, got " + std::to_string(n));
  if (d < 1) throw std::invalid_argument("DMP: a demonstration needs at least one DoF");
  if (!(p.rate > 0)) throw std::invalid_argument("DMP: rate must be positive");
  DmpLearned L;
  L.parameters = p;
  L.tau = p.tau ? *p.tau : LaiTau(static_cast<int>(n));
  L.K = p.K;
  L.D = p.D ? *p.D : p.K / 4;
  const double dt = 1 / p.rate;
  L.phase = DmpPhase(static_cast<int>(n), p.alpha, L.tau, dt);
  DmpBasis(p.num_basis, p.alpha, p.width, L.centres, L.inv_var);
  L.psi = DmpActivations(L.phase, L.centres, L.inv_var);
  L.velocity = ForwardDifference(y, p.rate);
  L.acceleration = ForwardDifference(L.velocity, p.rate);
  const Eigen::RowVectorXd g = y.row(n - 1), y0 = y.row(0);
  L.forcing.resize(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = L.phase[i];
    for (Eigen::Index k = 0; k < d; ++k)
      L.forcing(i, k) = (L.tau * L.tau * L.acceleration(i, k) + L.D * L.tau * L.velocity(i, k)) / (L.K * x) - (g[k] - y(i, k)) / x + (g[k] - y0[k]);
  }
  if (learner == DmpLearner::kLaiRatio) {
    const Eigen::VectorXd denom = (L.psi.transpose() * L.phase).array() + 1e-5;
    L.weights = (L.psi.transpose() * L.forcing).array().colwise() / denom.array();
  } else {
    // The generator's forcing is linear in w: f_i = Σ_j Φ_ij w_j with Φ_ij = x_i ψ_ij / (Σ_j ψ_ij + 10⁻³).
    Eigen::MatrixXd Phi = L.psi;
    for (Eigen::Index i = 0; i < n; ++i) Phi.row(i) *= L.phase[i] / (L.psi.row(i).sum() + 1e-3);
    L.weights = Phi.colPivHouseholderQr().solve(L.forcing);
  }
  return L;
}

DmpRollout RolloutDmp(const DmpLearned& dmp, int n, const Eigen::Ref<const Eigen::MatrixXd>& obs, const Eigen::Ref<const Eigen::VectorXd>& goal,
                      const DmpRolloutOptions& o) {
  const Eigen::Index d = dmp.weights.cols(), L = obs.rows();
  if (obs.cols() != d || goal.size() != d)
    throw std::invalid_argument("DMP rollout: observation and goal need " + std::to_string(d) + " columns like the weights");
  if (L < 2) throw std::invalid_argument("DMP rollout: the observation needs at least 2 samples");
  if (L > n) throw std::invalid_argument("DMP rollout: the observation (" + std::to_string(L) + " samples) is longer than the rollout (" + std::to_string(n) + ")");
  const DmpParameters& p = dmp.parameters;
  DmpRollout r;
  r.tau = o.tau ? *o.tau : LaiTau(n);
  r.K = o.K ? *o.K : dmp.K;
  r.D = o.D ? *o.D : r.K / 4;
  const double dt = 1 / p.rate;
  r.phase = DmpPhase(n, p.alpha, r.tau, dt);
  Eigen::VectorXd c, h;
  DmpBasis(p.num_basis, p.alpha, p.width, c, h);
  if (dmp.weights.rows() != c.size()) throw std::invalid_argument("DMP rollout: weights and basis differ in size");
  r.psi = DmpActivations(r.phase, c, h);
  r.forcing.resize(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = r.psi.row(i).sum() + 1e-3;
    for (Eigen::Index k = 0; k < d; ++k) r.forcing(i, k) = r.phase[i] * r.psi.row(i).dot(dmp.weights.col(k)) / s;
  }
  r.position.resize(n, d);
  r.velocity.resize(n, d);
  r.acceleration.resize(n, d);
  r.position.topRows(L) = obs;
  r.velocity.topRows(L) = ForwardDifference(obs, p.rate);
  r.acceleration.topRows(L) = ForwardDifference(r.velocity.topRows(L), p.rate);
  const Eigen::RowVectorXd y0 = obs.row(0);
  for (Eigen::Index i = L; i < n; ++i) {
    r.position.row(i) = r.position.row(i - 1) + dt * r.velocity.row(i - 1);
    r.velocity.row(i) = r.velocity.row(i - 1) + dt * r.acceleration.row(i - 1);
    const double x = r.phase[i];
    for (Eigen::Index k = 0; k < d; ++k)
      r.acceleration(i, k) = (r.K * (goal[k] - r.position(i, k)) + x * r.K * (r.forcing(i, k) - (goal[k] - y0[k]))) / (r.tau * r.tau) -
                             r.D * r.velocity(i, k) / r.tau;
  }
  return r;
}

}  // namespace phri
