#pragma once
/// @file
/// Dynamic movement primitives (Pastor et al. 2009, thesis eq 2.21–2.24) in the conventions of
/// the thesis author's reference code (reference/lai-dmp/README.md), for any number of DoF,
/// every DoF with its own weights and no coupling between them:
/// - phase: x_1 = 1, x_{i+1} = x_i + Δt (−α τ x_i) — τ multiplies the phase rate;
/// - basis: centres c_j = exp(−α s_j), s_j evenly on [0, 1]; h_j = 1/(width (c_{j+1} − c_j))²,
///   h_M = h_{M−1}; ψ_ij = exp(−½ h_j (x_i − c_j)²);
/// - τ from the trajectory length when not given (thesis eq 4.13):
///   τ(N) = 2.22 e^{−0.01292 N} + 0.4684 e^{−0.001595 N};
/// - transformation system, integrated by explicit Euler on (y, ẏ):
///   ÿ = [K (g − y) + x K (f − (g − y0))]/τ² − D ẏ/τ,  f = x Σ_j ψ_j w_j / (Σ_j ψ_j + 10⁻³).

#include <Eigen/Core>
#include <optional>

namespace phri {

struct DmpParameters {
  double alpha = 0.8;       ///< phase decay
  int num_basis = 30;       ///< M
  double width = 0.55;      ///< basis width factor
  double rate = 100;        ///< samples per second (Δt = 1/rate)
  std::optional<double> tau;  ///< default: LaiTau(number of samples)
  double K = 80;            ///< spring
  std::optional<double> D;  ///< default: K/4
};

/// The trajectory-length model for τ (thesis eq 4.13).
double LaiTau(int num_samples);

/// Weight learners: the per-basis ratio of the reference code,
///   w_j = Σ_i ψ_ij f_i / (Σ_i ψ_ij x_i + 10⁻⁵),
/// or global least squares on the forcing as the generator evaluates it (thesis eq 2.24),
///   min_w Σ_i (f_i − x_i Σ_j ψ_ij w_j / (Σ_j ψ_ij + 10⁻³))².
enum class DmpLearner { kLaiRatio, kLeastSquares };

struct DmpLearned {
  double tau = 0, K = 0, D = 0;
  DmpParameters parameters;  ///< as learned (alpha, basis, width, rate are inherited by rollouts)
  Eigen::MatrixXd weights;   ///< M x d
  // What learning used, for inspection and tests.
  Eigen::VectorXd phase, centres, inv_var;
  Eigen::MatrixXd psi, velocity, acceleration, forcing;  ///< N x M and N x d
};

/// Learns from one demonstration (N x d positions, N ≥ 3) with velocities and accelerations by
/// forward differences (the last row repeated), goal the last sample and start the first; the
/// forcing target is f_i = (τ² a_i + D τ v_i)/(K x_i) − (g − y_i)/x_i + (g − y0).
DmpLearned LearnDmp(const Eigen::Ref<const Eigen::MatrixXd>& positions, const DmpParameters& p, DmpLearner learner = DmpLearner::kLaiRatio);

struct DmpRolloutOptions {
  std::optional<double> tau;  ///< default: LaiTau(num_samples) — not inherited from learning
  std::optional<double> K;    ///< default: the learned K
  std::optional<double> D;    ///< default: K/4 of the effective K
};

struct DmpRollout {
  double tau = 0, K = 0, D = 0;
  Eigen::VectorXd phase;
  Eigen::MatrixXd psi, position, velocity, acceleration, forcing;  ///< num_samples x d
};

/// Generates num_samples from an observed prefix (L x d, L ≥ 2; copied, with forward-difference
/// velocity and acceleration) towards `goal` (d), continuing at the absolute sample index.
/// Throws std::invalid_argument for mismatched sizes or an observation longer than the rollout.
DmpRollout RolloutDmp(const DmpLearned& dmp, int num_samples, const Eigen::Ref<const Eigen::MatrixXd>& observation,
                      const Eigen::Ref<const Eigen::VectorXd>& goal, const DmpRolloutOptions& options = {});

/// Phase, centres and widths, and activations as defined above.
Eigen::VectorXd DmpPhase(int num_samples, double alpha, double tau, double dt);
void DmpBasis(int num_basis, double alpha, double width, Eigen::VectorXd& centres, Eigen::VectorXd& inv_var);
Eigen::MatrixXd DmpActivations(const Eigen::Ref<const Eigen::VectorXd>& phase, const Eigen::Ref<const Eigen::VectorXd>& centres,
                               const Eigen::Ref<const Eigen::VectorXd>& inv_var);

}  // namespace phri
