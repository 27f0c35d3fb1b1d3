#pragma once
/// @file
/// Inverse dynamics through Simbody, as OpenSim 4.6 computes it: the model's joints as
/// FunctionBased mobilizers, calcResidualForceIgnoringConstraints. Kept as an independent
/// implementation to check msk::InverseDynamics (Newton–Euler) against; it allocates per call.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "msk/id/inverse_dynamics.hpp"

namespace msk {

class SimbodyInverseDynamics {
 public:
  SimbodyInverseDynamics(const Model& model, InverseDynamicsOptions options = {});
  ~SimbodyInverseDynamics();
  /// As InverseDynamics::Calc.
  void Calc(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
            const Eigen::Ref<const Eigen::VectorXd>& udot, const std::vector<AppliedLoad>& loads, Eigen::Ref<Eigen::VectorXd> tau);

 private:
  struct Impl;
  const Model& model_;
  std::unique_ptr<Impl> impl_;
  std::vector<CoordinateLimitForce> limits_;
};

}  // namespace msk
