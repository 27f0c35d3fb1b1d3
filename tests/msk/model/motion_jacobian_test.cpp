#include "msk/model/motion_jacobian.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

TEST_CASE("motion Jacobian: every marker's analytic Jacobian equals central differences of the forward kinematics") {
  // MoBL-ARMS (couplers, spline wrist axes), gait10dof18musc (spline knee translations),
  // Rajagopal 2016 (coupled knee_angle_beta, universal joints), at random poses.
  for (const std::string& file : {test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"),
                                  test::ReferencePath("reference/opensim-models/gait10dof18musc/subject01.osim"),
                                  test::ReferencePath("reference/opensim-models/rajagopal2016/Rajagopal2016.osim")}) {
    const msk::Model m = msk::ReadOsim(file);
    const std::vector<int> ind = m.IndependentCoordinates();
    const Eigen::Index n = static_cast<Eigen::Index>(ind.size());
    msk::KinematicsWorkspace kin(m), kp(m), km(m);
    msk::MotionJacobianWorkspace ws(m, ind);
    std::mt19937 rng(3);
    double worst = 0;
    for (int pose = 0; pose < 5; ++pose) {
      Eigen::VectorXd q = m.DefaultCoordinates();
      for (int c : ind) {
        const auto& co = m.coordinates[static_cast<size_t>(c)];
        std::uniform_real_distribution<double> u(co.range_min, co.range_max);
        q[c] = co.range_max > co.range_min ? u(rng) : q[c];
      }
      msk::ApplyCouplers(m, q);
      msk::CalcBodyPoses(m, kin, q);
      msk::CalcMotionJacobians(m, kin, q, ws);
      Eigen::Matrix3Xd J(3, n), fd(3, n);
      for (const auto& mk : m.markers) {
        const Eigen::Vector3d p = kin.X_GB[static_cast<size_t>(mk.body)] * mk.location;
        msk::CalcPointJacobian(ws, mk.body, p, J);
        for (Eigen::Index k = 0; k < n; ++k) {
          const double h = 1e-6;
          Eigen::VectorXd qp = q, qm = q;
          qp[ind[static_cast<size_t>(k)]] += h;
          qm[ind[static_cast<size_t>(k)]] -= h;
          msk::ApplyCouplers(m, qp);
          msk::ApplyCouplers(m, qm);
          msk::CalcBodyPoses(m, kp, qp);
          msk::CalcBodyPoses(m, km, qm);
          fd.col(k) = (kp.X_GB[static_cast<size_t>(mk.body)] * mk.location - km.X_GB[static_cast<size_t>(mk.body)] * mk.location) / (2 * h);
        }
        worst = test::Worst(worst, (J - fd).cwiseAbs().maxCoeff());
      }
    }
    INFO(m.name << ": worst |J - finite difference| " << worst << " m per unit coordinate");
    CHECK(worst < 1e-7);
  }
}
