#include "phri/gauss/committee_machine.hpp"

#include <stdexcept>

namespace phri {

CommitteeMachine CommitteeMachine::Split(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y, int members,
                                         const SeKernel& kernel) {
  if (members < 1 || members > X.rows()) throw std::invalid_argument("BCM: 1 ≤ members ≤ number of samples");
  CommitteeMachine bcm(kernel);
  const Eigen::Index n = X.rows();
  Eigen::Index at = 0;
  for (int m = 0; m < members; ++m) {
    const Eigen::Index len = n / members + (m < n % members ? 1 : 0);
    bcm.Add(X.middleRows(at, len), y.segment(at, len));
    at += len;
  }
  return bcm;
}

void CommitteeMachine::Add(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y) {
  members_.emplace_back(X, y, kernel_);
}

GpPrediction CommitteeMachine::Predict(const Eigen::Ref<const Eigen::MatrixXd>& Xs) const {
  if (members_.empty()) throw std::invalid_argument("BCM: no members");
  const Eigen::Index m = Xs.rows();
  Eigen::VectorXd precision = Eigen::VectorXd::Constant(m, -(num_members() - 1) / kernel_.signal_variance);  // −(M−1) K**⁻¹
  Eigen::VectorXd weighted = Eigen::VectorXd::Zero(m);
  for (const GaussianProcess& g : members_) {
    const GpPrediction p = g.Predict(Xs);
    const Eigen::VectorXd inv = p.variance.cwiseMax(1e-300).cwiseInverse();
    precision += inv;
    weighted += inv.cwiseProduct(p.mean);
  }
  GpPrediction out;
  out.variance = precision.cwiseInverse();
  out.mean = out.variance.cwiseProduct(weighted);
  return out;
}

}  // namespace phri
