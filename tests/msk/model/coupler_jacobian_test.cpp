// The coupler Jacobian against central differences of the couplers themselves.

#include "msk/model/coupler_jacobian.hpp"

#include <catch2/catch.hpp>

#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

TEST_CASE("coupler jacobian: MoBL-ARMS dq/dq_ind equals central differences of the couplers") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const std::vector<int> ind = model.IndependentCoordinates();
  Eigen::VectorXd q = model.DefaultCoordinates();
  q[model.GetCoordinate("shoulder_elv")] = 1.1;
  q[model.GetCoordinate("elv_angle")] = 0.4;
  q[model.GetCoordinate("deviation")] = 0.2;  // on the second piece of the 3-knot wrist spline
  q[model.GetCoordinate("flexion")] = -0.5;
  msk::ApplyCouplers(model, q);
  Eigen::MatrixXd J(model.num_coordinates(), static_cast<Eigen::Index>(ind.size()));
  msk::CalcCouplerJacobian(model, q, ind, J);
  double worst = 0;
  int nonzero_dependent = 0;
  for (size_t k = 0; k < ind.size(); ++k) {
    const double h = 1e-6;
    Eigen::VectorXd qp = q, qm = q;
    qp[ind[k]] += h;
    qm[ind[k]] -= h;
    msk::ApplyCouplers(model, qp);
    msk::ApplyCouplers(model, qm);
    const Eigen::VectorXd fd = (qp - qm) / (2 * h);
    worst = test::Worst(worst, (fd - J.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff());
    for (int c = 0; c < model.num_coordinates(); ++c) nonzero_dependent += model.coordinates[c].coupler >= 0 && std::abs(J(c, k)) > 1e-3;
  }
  CHECK(worst < 1e-8);
  CHECK(nonzero_dependent == 13);  // every coupler-dependent coordinate follows exactly one
}
