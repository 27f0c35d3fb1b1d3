#include "phri/mp/phrip.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

#include "phri/align/cubic_spline.hpp"
#include "phri/align/dtw.hpp"

namespace phri {
namespace {

// A rollout of one or more DoF from rest at y0 towards g with the template's phase and gains.
Eigen::MatrixXd RolloutFromRest(const DmpLearned& t, int N, const Eigen::Ref<const Eigen::VectorXd>& y0, const Eigen::Ref<const Eigen::VectorXd>& g) {
  Eigen::MatrixXd obs(2, y0.size());
  obs.row(0) = y0.transpose();
  obs.row(1) = y0.transpose();  // two equal samples: at rest
  DmpRolloutOptions o;
  o.tau = t.tau;
  o.K = t.K;
  o.D = t.D;
  return RolloutDmp(t, N, obs, g, o).position;
}

}  // namespace

Phrip::Phrip(const std::vector<PhripDemonstration>& demos, const PhripOptions& options) : options_(options) {
  if (demos.size() < 2) throw std::invalid_argument("pHRIP: needs at least 2 demonstrations");
  n_ = static_cast<int>(demos[0].positions.cols());
  d_ = static_cast<int>(demos[0].forces.cols());
  M_ = options.dmp.num_basis;
  double mean_length = 0;
  for (const auto& dm : demos) {
    if (dm.positions.cols() != n_ || dm.forces.cols() != d_) throw std::invalid_argument("pHRIP: every demonstration needs the same DoF");
    mean_length += static_cast<double>(dm.positions.rows()) / static_cast<double>(demos.size());
  }
  N_ = options.rollout_samples > 0 ? options.rollout_samples : static_cast<int>(std::lround(mean_length));
  // The rollout template: basis, gains and τ of an N_-sample trajectory.
  DmpParameters p = options.dmp;
  if (!p.tau) p.tau = LaiTau(N_);
  template_ = LearnDmp(demos[0].positions, p, options.learner);
  template_.tau = *p.tau;
  Eigen::MatrixXd Theta(static_cast<Eigen::Index>(demos.size()), d_ * options.force_samples + n_ * M_ + n_);
  for (size_t j = 0; j < demos.size(); ++j) Theta.row(static_cast<Eigen::Index>(j)) = Parameters(demos[j]).transpose();
  prior_ = FitGaussian(Theta, options.ridge);
  U_ = (Theta.rowwise() - prior_.mean.transpose()).transpose() / std::sqrt(static_cast<double>(demos.size()));
  // Affine map of each DoF's rollout in (w_k, g_k) and y0_k, by superposition of unit rollouts.
  B_.assign(static_cast<size_t>(n_), Eigen::MatrixXd());
  S_.resize(N_, n_);
  DmpLearned one = template_;
  one.weights = Eigen::MatrixXd::Zero(M_, 1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1), unit = Eigen::VectorXd::Ones(1);
  Eigen::MatrixXd Bk(N_, M_ + 1);
  for (int j = 0; j < M_; ++j) {
    one.weights.setZero();
    one.weights(j, 0) = 1;
    Bk.col(j) = RolloutFromRest(one, N_, zero, zero).col(0);
  }
  one.weights.setZero();
  Bk.col(M_) = RolloutFromRest(one, N_, zero, unit).col(0);
  const Eigen::VectorXd S = RolloutFromRest(one, N_, unit, zero).col(0);
  for (int k = 0; k < n_; ++k) {
    B_[static_cast<size_t>(k)] = Bk;  // the DoF share phase and gains: the same map
    S_.col(k) = S;
  }
}

Eigen::VectorXd Phrip::Parameters(const PhripDemonstration& demo) const {
  const int z = options_.force_samples;
  Eigen::VectorXd theta(d_ * z + n_ * M_ + n_);
  // Forces resampled to z samples over the movement's normalised time (natural cubic spline).
  const Eigen::Index T = demo.forces.rows();
  if (T < 2) throw std::invalid_argument("pHRIP: a demonstration needs at least 2 force samples");
  const NaturalCubicSpline force(Eigen::VectorXd::LinSpaced(T, 0, 1), demo.forces);
  const Eigen::MatrixXd Fz = force.Sample(Eigen::VectorXd::LinSpaced(z, 0, 1));
  for (int f = 0; f < d_; ++f) theta.segment(f * z, z) = Fz.col(f);
  DmpParameters p = options_.dmp;
  const DmpLearned L = LearnDmp(demo.positions, p, options_.learner);
  for (int k = 0; k < n_; ++k) theta.segment(d_ * z + k * M_, M_) = L.weights.col(k);
  theta.tail(n_) = demo.positions.row(demo.positions.rows() - 1).transpose();
  return theta;
}

DmpLearned Phrip::Template(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  DmpLearned t = template_;
  t.weights.resize(M_, n_);
  for (int k = 0; k < n_; ++k) t.weights.col(k) = theta.segment(d_ * options_.force_samples + k * M_, M_);
  return t;
}

Eigen::MatrixXd Phrip::Trajectory(const Eigen::Ref<const Eigen::VectorXd>& theta, const Eigen::Ref<const Eigen::VectorXd>& start) const {
  return RolloutFromRest(Template(theta), N_, start, theta.tail(n_));
}

PhripInference Phrip::Infer(const Eigen::Ref<const Eigen::MatrixXd>& pos, const Eigen::Ref<const Eigen::MatrixXd>& forces,
                            const Eigen::Ref<const Eigen::MatrixXd>& reference, PhripObservation what, double noise_variance,
                            double trajectory_variance, const Eigen::VectorXd* goal, Eigen::MatrixXd* covariance) const {
  if (pos.cols() != n_ || reference.cols() != n_) throw std::invalid_argument("pHRIP: positions and reference need " + std::to_string(n_) + " columns");
  // eq 4.7
  return InferAtPhase(pos, forces, OpenEndAlignment(pos, reference), static_cast<int>(reference.rows()), what, noise_variance, trajectory_variance, goal,
                      covariance);
}

PhripInference Phrip::InferAtPhase(const Eigen::Ref<const Eigen::MatrixXd>& pos, const Eigen::Ref<const Eigen::MatrixXd>& forces,
                                   const std::vector<int>& phase_index, int reference_rows, PhripObservation what, double noise_variance,
                                   double trajectory_variance, const Eigen::VectorXd* goal, Eigen::MatrixXd* covariance) const {
  if (pos.cols() != n_) throw std::invalid_argument("pHRIP: positions need " + std::to_string(n_) + " columns");
  const bool use_force = what != PhripObservation::kTrajectoryOnly, use_traj = what != PhripObservation::kForceOnly;
  if (use_force && (forces.cols() != d_ || forces.rows() != pos.rows()))
    throw std::invalid_argument("pHRIP: forces need " + std::to_string(d_) + " columns and a row per observed position");
  if (static_cast<Eigen::Index>(phase_index.size()) != pos.rows() || reference_rows < 1)
    throw std::invalid_argument("pHRIP: a phase index per observed sample and a reference of at least one row are needed");
  PhripInference out;
  out.phase_index = phase_index;
  const double r = static_cast<double>(reference_rows);
  const Eigen::Index v = pos.rows();
  const int z = options_.force_samples, p = static_cast<int>(prior_.mean.size());
  auto rho = [&](Eigen::Index x) { return (out.phase_index[static_cast<size_t>(x)] + 1) / r; };
  out.phase = rho(v - 1);
  if (!use_traj) {
    // eq 4.9–4.10 by selection; samples that land on the same θ entry are merged (their mean,
    // with variance σ²/count — the same posterior).
    std::map<int, std::pair<double, int>> sel;
    for (int f = 0; f < d_; ++f)
      for (Eigen::Index x = 0; x < v; ++x) {
        const int idx = f * z + std::clamp(static_cast<int>(std::lround(z * rho(x))) - 1, 0, z - 1);
        auto& s = sel[idx];
        s.first += forces(x, f);
        s.second += 1;
      }
    std::vector<int> idx;
    Eigen::VectorXd values(static_cast<Eigen::Index>(sel.size())), noise(static_cast<Eigen::Index>(sel.size()));
    Eigen::Index k = 0;
    for (const auto& [i, s] : sel) {
      idx.push_back(i);
      values[k] = s.first / s.second;
      noise[k] = noise_variance / s.second;
      ++k;
    }
    // A = diag(noise) + Σ_SS with Σ = U Uᵀ + rI (K demonstrations): by Woodbury the solve is
    // K x K, A⁻¹ = Λ⁻¹ − Λ⁻¹ U_S (I + U_Sᵀ Λ⁻¹ U_S)⁻¹ U_Sᵀ Λ⁻¹ with Λ = diag(noise) + rI;
    // then the posterior mean is μ + (U U_Sᵀ + r I_{:,S}) A⁻¹ (χ − μ_S) (eq 4.12).
    if (!options_.low_rank) {  // dense: A = diag(noise) + Σ_SS by Cholesky (the cross-check of the fast path)
      Eigen::MatrixXd SO(p, k), A(k, k);
      for (Eigen::Index a = 0; a < k; ++a) SO.col(a) = prior_.covariance.col(idx[static_cast<size_t>(a)]);
      for (Eigen::Index a = 0; a < k; ++a) A.row(a) = SO.row(idx[static_cast<size_t>(a)]);
      A.diagonal() += noise;
      Eigen::VectorXd e(k);
      for (Eigen::Index a = 0; a < k; ++a) e[a] = values[a] - prior_.mean[idx[static_cast<size_t>(a)]];
      out.theta = prior_.mean + SO * Eigen::LLT<Eigen::MatrixXd>(A).solve(e);
    }
    const Eigen::Index K = U_.cols();
    Eigen::MatrixXd US(k, K);
    Eigen::VectorXd e(k), lambda_inv(k);
    for (Eigen::Index a = 0; a < k; ++a) {
      const int i = idx[static_cast<size_t>(a)];
      US.row(a) = U_.row(i);
      e[a] = values[a] - prior_.mean[i];
      lambda_inv[a] = 1.0 / (noise[a] + options_.ridge);
    }
    const Eigen::MatrixXd LUS = lambda_inv.asDiagonal() * US;  // Λ⁻¹ U_S
    Eigen::MatrixXd C = US.transpose() * LUS;
    C.diagonal().array() += 1;
    const Eigen::VectorXd le = lambda_inv.cwiseProduct(e);
    const Eigen::VectorXd y = le - LUS * Eigen::LLT<Eigen::MatrixXd>(C).solve(US.transpose() * le);  // A⁻¹ e
    if (options_.low_rank) {
      out.theta = prior_.mean + U_ * (US.transpose() * y);
      for (Eigen::Index a = 0; a < k; ++a) out.theta[idx[static_cast<size_t>(a)]] += options_.ridge * y[a];
    }
    if (covariance) {  // Σ − Σ_{:,S} A⁻¹ Σ_{S,:}, A = diag(noise) + Σ_SS (dense: p is a few hundred)
      Eigen::MatrixXd SO(p, k), A(k, k);
      for (Eigen::Index a = 0; a < k; ++a) SO.col(a) = prior_.covariance.col(idx[static_cast<size_t>(a)]);
      for (Eigen::Index a = 0; a < k; ++a) A.row(a) = SO.row(idx[static_cast<size_t>(a)]);
      A.diagonal() += noise;
      *covariance = prior_.covariance - SO * Eigen::LLT<Eigen::MatrixXd>(A).solve(SO.transpose());
    }
  } else {
    // General linear observations: force selections and trajectory rows of the rollout map.
    const Eigen::Index rows = (use_force ? v * d_ : 0) + v * n_;
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(rows, p);
    Eigen::VectorXd chi(rows);
    Eigen::Index row = 0;
    if (use_force)
      for (int f = 0; f < d_; ++f)
        for (Eigen::Index x = 0; x < v; ++x, ++row) {
          H(row, f * z + std::clamp(static_cast<int>(std::lround(z * rho(x))) - 1, 0, z - 1)) = 1;
          chi[row] = forces(x, f);
        }
    const Eigen::RowVectorXd y0 = pos.row(0);
    // With both observed, position rows are scaled by σ_F/σ_T so that one variance σ_F² weighs
    // each observation by its own noise.
    const double w = use_force && trajectory_variance > 0 ? std::sqrt(noise_variance / trajectory_variance) : 1.0;
    for (int kk = 0; kk < n_; ++kk)
      for (Eigen::Index x = 0; x < v; ++x, ++row) {
        const int s = std::clamp(static_cast<int>(std::lround(N_ * rho(x))) - 1, 0, N_ - 1);
        H.block(row, d_ * z + kk * M_, 1, M_) = w * B_[static_cast<size_t>(kk)].row(s).head(M_);
        H(row, d_ * z + n_ * M_ + kk) = w * B_[static_cast<size_t>(kk)](s, M_);
        chi[row] = w * (pos(x, kk) - S_(s, kk) * y0[kk]);
      }
    out.theta = ConditionLinear(prior_, H, chi, noise_variance, covariance);
  }
  if (goal) {
    if (goal->size() != n_) throw std::invalid_argument("pHRIP: the goal needs " + std::to_string(n_) + " entries");
    out.theta.tail(n_) = *goal;
    if (covariance) {  // a goal given is known: no spread
      covariance->bottomRows(n_).setZero();
      covariance->rightCols(n_).setZero();
    }
  }
  out.trajectory = Continue(out.theta, pos, out.phase);
  return out;
}

// The robot continues from its last position at the estimated phase: a rollout from the
// observed start, with its first samples replaced by the observation warped onto the phase.
Eigen::MatrixXd Phrip::Continue(const Eigen::Ref<const Eigen::VectorXd>& theta, const Eigen::Ref<const Eigen::MatrixXd>& pos, double phase) const {
  return ContinueOver(theta, pos, static_cast<int>(std::lround(phase * N_)), N_, template_.tau);
}

Eigen::MatrixXd Phrip::ContinueOver(const Eigen::Ref<const Eigen::VectorXd>& theta, const Eigen::Ref<const Eigen::MatrixXd>& pos, int start, int samples,
                                    double tau) const {
  if (samples < 3 || !(tau > 0)) throw std::invalid_argument("pHRIP: a rollout needs at least 3 samples and τ > 0");
  if (pos.rows() < 2 || pos.cols() != n_) throw std::invalid_argument("pHRIP: the observation needs at least 2 rows of " + std::to_string(n_) + " positions");
  const int k_star = std::clamp(start, 2, samples);
  const NaturalCubicSpline prefix(Eigen::VectorXd::LinSpaced(pos.rows(), 0, 1), pos);
  Eigen::MatrixXd obs = prefix.Sample(Eigen::VectorXd::LinSpaced(k_star, 0, 1));
  DmpRolloutOptions o;
  o.tau = tau;
  o.K = template_.K;
  o.D = template_.D;
  return RolloutDmp(Template(theta), samples, obs, theta.tail(n_), o).position;
}

std::vector<Eigen::MatrixXd> Phrip::SampleTrajectories(const PhripInference& inference, const Eigen::Ref<const Eigen::MatrixXd>& covariance,
                                                       const Eigen::Ref<const Eigen::MatrixXd>& positions, int samples, std::uint64_t seed) const {
  const Eigen::Index p = inference.theta.size();
  if (covariance.rows() != p || covariance.cols() != p) throw std::invalid_argument("pHRIP: the covariance must be " + std::to_string(p) + " x " + std::to_string(p));
  if (samples < 1) throw std::invalid_argument("pHRIP: at least one sample");
  // One factorisation for every draw: L Lᵀ = Σ (+ jitter for a semi-definite Σ, as a fixed goal makes it).
  Eigen::MatrixXd S = covariance;
  double jitter = 1e-12 * std::max(1.0, S.diagonal().maxCoeff());
  Eigen::LLT<Eigen::MatrixXd> llt(S);
  while (llt.info() != Eigen::Success && jitter < 1) {
    S.diagonal().array() += jitter;
    llt.compute(S);
    jitter *= 10;
  }
  if (llt.info() != Eigen::Success) throw std::runtime_error("pHRIP: the posterior covariance is not positive semi-definite");
  const Eigen::MatrixXd L = llt.matrixL();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Eigen::MatrixXd> out;
  out.reserve(static_cast<std::size_t>(samples));
  Eigen::VectorXd z(p);
  for (int s = 0; s < samples; ++s) {
    for (Eigen::Index i = 0; i < p; ++i) z[i] = n01(rng);
    out.push_back(Continue(inference.theta + L * z, positions, inference.phase));
  }
  return out;
}

TrajectoryBand BandOf(const std::vector<Eigen::MatrixXd>& trajectories, double level) {
  if (trajectories.empty()) throw std::invalid_argument("BandOf: no trajectories");
  if (!(level > 0 && level < 1)) throw std::invalid_argument("BandOf: the level must lie in (0, 1)");
  const Eigen::Index r = trajectories[0].rows(), c = trajectories[0].cols();
  for (const auto& t : trajectories)
    if (t.rows() != r || t.cols() != c) throw std::invalid_argument("BandOf: trajectories of different sizes");
  TrajectoryBand b;
  b.mean = Eigen::MatrixXd::Zero(r, c);
  b.lower.resize(r, c);
  b.upper.resize(r, c);
  std::vector<double> v(trajectories.size());
  auto quantile = [&](double q) {  // v sorted
    const double at = q * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < c; ++j) {
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = trajectories[k](i, j);
      std::sort(v.begin(), v.end());
      double sum = 0;
      for (double x : v) sum += x;
      b.mean(i, j) = sum / static_cast<double>(v.size());
      b.lower(i, j) = quantile((1 - level) / 2);
      b.upper(i, j) = quantile((1 + level) / 2);
    }
  return b;
}

}  // namespace phri
