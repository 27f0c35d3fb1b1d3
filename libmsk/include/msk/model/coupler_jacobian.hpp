#pragma once
/// @file
/// How the whole coordinate vector moves with the independent coordinates: J = ∂q/∂q_ind,
/// the chain rule through the coupler constraints q_dep = s·f(q_ind). Generalized forces in all
/// coordinates reduce to the independent ones as τ_ind = Jᵀ τ (virtual work), which is what
/// static optimisation balances when the couplers are enforced.

#include <Eigen/Core>
#include <vector>

#include "msk/model/model.hpp"

namespace msk {

/// J (nq x independent.size()) at q (dependent coordinates consistent): rows of the
/// independent coordinates are unit rows, rows of coupler-dependent ones follow
/// ∂q_dep/∂q_ind = s·f'(q_indep)·∂q_indep/∂q_ind in coupler evaluation order, all other rows
/// (locked coordinates) are zero.
void CalcCouplerJacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, const std::vector<int>& independent,
                         Eigen::Ref<Eigen::MatrixXd> J);

}  // namespace msk
