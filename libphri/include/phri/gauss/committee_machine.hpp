#pragma once
/// @file
/// The Bayesian Committee Machine (Tresp 2000; thesis eq B.4–B.5): M Gaussian processes, each
/// trained on its own subset of the data (so training costs M·(N/M)³ instead of N³), their
/// predictions N(μ_i, σ_i²) combined as
///   σ̂⁻² = Σ_i σ_i⁻² − (M − 1) K**⁻¹,   μ̂ = σ̂² Σ_i σ_i⁻² μ_i,
/// with K** the prior variance at the test point. Offline (split a data set) or online (add a
/// member as each batch of data arrives).

#include <Eigen/Core>
#include <vector>

#include "phri/gauss/gp_regression.hpp"

namespace phri {

class CommitteeMachine {
 public:
  explicit CommitteeMachine(const SeKernel& kernel) : kernel_(kernel) {}

  /// Offline: the data split into `members` consecutive subsets of (nearly) equal size.
  static CommitteeMachine Split(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, int members,
                                const SeKernel& kernel);

  /// Online: one more member trained on a new batch.
  void Add(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y);

  int num_members() const { return static_cast<int>(members_.size()); }
  const GaussianProcess& member(int i) const { return members_[static_cast<size_t>(i)]; }

  /// Combined latent mean and variance at the rows of Xs.
  GpPrediction Predict(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const;

 private:
  SeKernel kernel_;
  std::vector<GaussianProcess> members_;
};

}  // namespace phri
