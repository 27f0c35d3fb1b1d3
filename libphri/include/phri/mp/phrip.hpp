#pragma once
/// @file
/// Interaction Primitives and Physical HRI Primitives (thesis §4.3–4.4, eq 4.3–4.12, docs/requirements.md §9).
/// Each demonstration j gives a parameter vector
///   θ_j = [F_1 … F_d (each force DoF resampled to z samples over the movement), w_1 … w_n (DMP
///          weights per DoF), g (goal, n)],
/// and the demonstrations a Gaussian N(μ_θ, Σ_θ) (eq 4.4–4.6, ridge-regularised). A partial
/// observation is phase-aligned to a reference by open-end DTW (eq 4.7); then
/// - pHRIP (force only): the observed forces select θ entries at z·ρ (eq 4.9–4.10);
/// - IP (trajectory only): the observed positions are affine in (w, g) through the DMP rollout
///   from the observed start, y = B θ + y_start-term, so they condition θ linearly;
/// - pHRIP (force + trajectory): both observations at once;
/// and the posterior mean (or a sample) drives the DMP, which continues from the last observed
/// position at the estimated phase.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "phri/gauss/gaussian.hpp"
#include "phri/mp/dmp.hpp"

namespace phri {

struct PhripDemonstration {
  Eigen::MatrixXd positions;  ///< N x n, on the robot clock
  Eigen::MatrixXd forces;     ///< T x d (any T ≥ 2), over the same movement
};

enum class PhripObservation { kForceOnly, kTrajectoryOnly, kForceAndTrajectory };

struct PhripOptions {
  DmpParameters dmp;           ///< rate, basis, K, … (tau from each demonstration's length unless set)
  DmpLearner learner = DmpLearner::kLeastSquares;
  int force_samples = 100;     ///< z
  double ridge = 1e-6;         ///< added to Σ_θ's diagonal
  int rollout_samples = 0;     ///< length of generated trajectories (0: mean demonstration length)
  bool low_rank = true;        ///< force-only conditioning in the K-dimensional demonstration space (Woodbury); false: dense Cholesky
};

struct PhripInference {
  Eigen::VectorXd theta;        ///< posterior mean
  std::vector<int> phase_index; ///< ρ as reference indices, per observed sample
  double phase = 0;             ///< ρ of the last observed sample, in (0, 1]
  Eigen::MatrixXd trajectory;   ///< the generated trajectory, rollout_samples x n

  /// The row of `trajectory` where the continuation starts: the estimated phase times its
  /// length, at least 2 and leaving at least one generated sample. What every score compares.
  int ContinuationStart() const {
    const int n = static_cast<int>(trajectory.rows());
    return std::clamp(static_cast<int>(std::lround(phase * n)), 2, n - 1);
  }
};

class Phrip {
 public:
  Phrip(const std::vector<PhripDemonstration>& demos, const PhripOptions& options);

  int num_dof() const { return n_; }
  int num_force_dof() const { return d_; }
  const Gaussian& prior() const { return prior_; }
  /// θ of one demonstration (how the prior was built).
  Eigen::VectorXd Parameters(const PhripDemonstration& demo) const;

  /// Infers from the first v samples of a new interaction: positions (v x n) and forces on the
  /// same clock (v x d; unused for kTrajectoryOnly), with `reference` (r x n) for the phase.
  /// noise_variance is the observation noise of forces (N²), or of positions (m²) when only the
  /// trajectory is observed; with both, `trajectory_variance` (m²) is the positions' (negative:
  /// the same value). `goal` (size n), if given, replaces the inferred goal before the rollout
  /// (the thesis' protocol, in which a reference trial to the same target supplies it).
  /// `covariance`, if given, receives the posterior covariance of θ, Σ_θ|obs = Σ − Σ Hᵀ (H Σ Hᵀ + R)⁻¹ H Σ
  /// (the rows and columns of a goal that `goal` fixes are zero).
  PhripInference Infer(const Eigen::Ref<const Eigen::MatrixXd>& positions, const Eigen::Ref<const Eigen::MatrixXd>& forces,
                       const Eigen::Ref<const Eigen::MatrixXd>& reference, PhripObservation what, double noise_variance,
                       double trajectory_variance = -1, const Eigen::VectorXd* goal = nullptr, Eigen::MatrixXd* covariance = nullptr) const;

  /// Infer with the phase alignment already made: `phase_index` gives each observed sample's
  /// row in a phase reference of `reference_rows` rows (eq 4.7, e.g. aligned in another space
  /// than the positions': pHRIP-q aligns the grip point its joint angles put the handle at).
  PhripInference InferAtPhase(const Eigen::Ref<const Eigen::MatrixXd>& positions, const Eigen::Ref<const Eigen::MatrixXd>& forces,
                              const std::vector<int>& phase_index, int reference_rows, PhripObservation what, double noise_variance,
                              double trajectory_variance = -1, const Eigen::VectorXd* goal = nullptr, Eigen::MatrixXd* covariance = nullptr) const;

  /// `samples` trajectories from p(θ | observation): θ drawn from N(inference.theta, covariance)
  /// (seeded), each rolled out as Infer rolls out the mean — from the same observed positions
  /// at the same estimated phase.
  std::vector<Eigen::MatrixXd> SampleTrajectories(const PhripInference& inference, const Eigen::Ref<const Eigen::MatrixXd>& covariance,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& positions, int samples, std::uint64_t seed) const;

  /// The continuation of θ over a rollout of its own length and τ (the phase rate): the observed
  /// positions (≥ 2 rows) warped onto its first `start` samples (clamped to [2, samples]), the
  /// rest generated towards θ's goal. Infer's trajectory is ContinueOver(θ, positions,
  /// phase·rollout_samples, rollout_samples, the template's τ).
  Eigen::MatrixXd ContinueOver(const Eigen::Ref<const Eigen::VectorXd>& theta, const Eigen::Ref<const Eigen::MatrixXd>& positions, int start, int samples,
                               double tau) const;
  int rollout_samples() const { return N_; }
  double rollout_tau() const { return template_.tau; }

  /// The trajectory of parameters θ from `start` (n): a DMP rollout of rollout_samples.
  Eigen::MatrixXd Trajectory(const Eigen::Ref<const Eigen::VectorXd>& theta, const Eigen::Ref<const Eigen::VectorXd>& start) const;

 private:
  DmpLearned Template(const Eigen::Ref<const Eigen::VectorXd>& theta) const;
  // The rollout of θ continuing the observed positions from the estimated phase.
  Eigen::MatrixXd Continue(const Eigen::Ref<const Eigen::VectorXd>& theta, const Eigen::Ref<const Eigen::MatrixXd>& positions, double phase) const;
  PhripOptions options_;
  int n_ = 0, d_ = 0, M_ = 0, N_ = 0;
  DmpLearned template_;  // basis, tau, K, D of the rollouts
  Gaussian prior_;
  Eigen::MatrixXd U_;  // (θ_j − μ)/√K as columns: Σ_θ = U Uᵀ + ridge·I, for low-rank conditioning
  // Affine map of the rollout positions: y(k, dof) = Σ B[dof](k, :)·θ_w,g + S[dof](k)·y0.
  std::vector<Eigen::MatrixXd> B_;
  Eigen::MatrixXd S_;
};

/// Per sample time and DoF over sampled trajectories (all the same size): their mean and the
/// central `level` band, between the (1 − level)/2 and (1 + level)/2 quantiles (linear
/// interpolation between order statistics).
struct TrajectoryBand {
  Eigen::MatrixXd mean, lower, upper;
};
TrajectoryBand BandOf(const std::vector<Eigen::MatrixXd>& trajectories, double level = 0.95);

}  // namespace phri
