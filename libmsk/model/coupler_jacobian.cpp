#include "msk/model/coupler_jacobian.hpp"

namespace msk {

void CalcCouplerJacobian(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, const std::vector<int>& independent,
                         Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  for (size_t k = 0; k < independent.size(); ++k) J(independent[k], static_cast<Eigen::Index>(k)) = 1.0;
  for (const int c : model.coupler_order) {
    const CouplerConstraint& k = model.couplers[static_cast<size_t>(c)];
    J.row(k.dependent) = k.scale_factor * k.function.Derivative(q[k.independent]) * J.row(k.independent);
  }
}

}  // namespace msk
