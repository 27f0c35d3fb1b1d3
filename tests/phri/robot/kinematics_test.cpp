#include "phri/robot/kinematics.hpp"

#include <catch2/catch.hpp>

#include "msk/io/csv_file.hpp"
#include "phri/core/error.hpp"
#include "phri/io/urdf_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const phri::RobotModel& Sawyer() {
  static const phri::RobotModel m = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  return m;
}

msk::CsvTable Reference(const std::string& name) { return msk::ReadCsv(test::ReferencePath("reference/pinocchio-sawyer/" + name), msk::CsvMissing::kAllowed); }

// Row r of a reference table without its id column.
Eigen::VectorXd Row(const msk::CsvTable& t, int r) { return t.values.row(r).tail(t.values.cols() - 1).transpose(); }

}  // namespace

TEST_CASE("sawyer: the chain from base to right_hand has the seven arm joints and the merged masses") {
  const auto& m = Sawyer();
  REQUIRE(m.num_joints() == 7);
  for (int i = 0; i < 7; ++i) CHECK(m.joints[i].name == "right_j" + std::to_string(i));
  // reference/pinocchio-sawyer/README.md: body masses after folding fixed links and the head.
  const double expected[7] = {6.901, 4.505, 1.745, 2.5097, 1.1137, 1.5625, 0.3292};
  for (int i = 0; i < 7; ++i) CHECK(m.bodies[i].mass == Approx(expected[i]).margin(2e-7));
  CHECK(m.joints[0].lower == Approx(-3.0503));
  CHECK(m.joints[0].velocity_limit == Approx(1.74));
}

TEST_CASE("sawyer: endpoint pose, Jacobian, RNEA and DLS equal Pinocchio 4.1 on 200 samples") {
  const auto& m = Sawyer();
  const auto q = Reference("q.csv"), v = Reference("v.csv"), a = Reference("a.csv"), xd = Reference("xdot.csv");
  const auto pose = Reference("pose.csv"), jac = Reference("jacobian.csv"), tau = Reference("rnea_tau.csv");
  const auto grav = Reference("gravity_tau.csv"), dls = Reference("dls_qdot.csv");
  REQUIRE(q.values.rows() == 200);
  phri::RobotWorkspace ws(m);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  Eigen::VectorXd qdot(7);
  double e_pose = 0, e_rot = 0, e_jac = 0, e_tau = 0, e_grav = 0, e_dls = 0;
  for (int r = 0; r < 200; ++r) {
    phri::CalcRobotKinematics(m, ws, Row(q, r));
    const Eigen::VectorXd p = Row(pose, r);
    e_pose = test::Worst(e_pose, (ws.X_WE.translation() - p.head<3>()).cwiseAbs().maxCoeff());
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) e_rot = test::Worst(e_rot, std::abs(ws.X_WE.linear()(i, k) - p[3 + 3 * i + k]));
    phri::CalcEndpointJacobian(m, ws, J);
    const Eigen::VectorXd jr = Row(jac, r);
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 7; ++k) e_jac = test::Worst(e_jac, std::abs(J(i, k) - jr[7 * i + k]));
    phri::CalcDampedLeastSquares(J, Row(xd, r), 0.1, qdot);
    e_dls = test::Worst(e_dls, (qdot - Row(dls, r)).cwiseAbs().maxCoeff());
    const Eigen::VectorXd t = phri::CalcInverseDynamics(m, ws, Row(q, r), Row(v, r), Row(a, r));
    e_tau = test::Worst(e_tau, ((t - Row(tau, r)).array().abs() / (1.0 + Row(tau, r).array().abs())).maxCoeff());
    const Eigen::VectorXd g = phri::CalcInverseDynamics(m, ws, Row(q, r), Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7));
    e_grav = test::Worst(e_grav, (g - Row(grav, r)).cwiseAbs().maxCoeff());
  }
  INFO("pose " << e_pose << " m, rotation " << e_rot << ", Jacobian " << e_jac << ", RNEA " << e_tau << " (rel), gravity "
               << e_grav << " N·m, DLS " << e_dls);
  // The bounds: 1e-9 m / 1e-9 rad, Jacobian 1e-9, RNEA 1e-8 N·m, DLS 1e-9.
  CHECK(e_pose < 1e-9);
  CHECK(e_rot < 1e-9);
  CHECK(e_jac < 1e-9);
  CHECK(e_tau < 1e-8);
  CHECK(e_grav < 1e-8);
  CHECK(e_dls < 1e-9);
}

TEST_CASE("sawyer: the Jacobian equals central differences of the forward kinematics") {
  const auto& m = Sawyer();
  phri::RobotWorkspace ws(m), ws_fd(m);
  Eigen::VectorXd q(7);
  q << 0.3, -0.8, 1.1, 1.4, -0.5, 0.9, 2.0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  phri::CalcRobotKinematics(m, ws, q);
  phri::CalcEndpointJacobian(m, ws, J);
  const double h = 1e-6;  // rad; central differences are accurate to O(h²) ≈ 1e-12, rounding ≈ 1e-10
  for (int k = 0; k < 7; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    phri::CalcRobotKinematics(m, ws_fd, qp);
    const phri::Transform Xp = ws_fd.X_WE;
    phri::CalcRobotKinematics(m, ws_fd, qm);
    const phri::Transform Xm = ws_fd.X_WE;
    const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::AngleAxisd d(Xp.linear() * Xm.linear().transpose());
    const Eigen::Vector3d w = d.axis() * d.angle() / (2 * h);
    CHECK((J.col(k).head<3>() - v).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((J.col(k).tail<3>() - w).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("sawyer: bad URDF input names the file and the problem") {
  CHECK_THROWS_WITH(phri::ReadUrdf("/nonexistent.urdf", "base", "right_hand"), Catch::Contains("/nonexistent.urdf: cannot open"));
  CHECK_THROWS_WITH(phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "left_hand"),
                    Catch::Contains("no link 'left_hand'") && Catch::Contains("right_l6"));
  const std::string dir = test::ScratchDir("urdf_bad");
  test::WriteText(dir + "/x.urdf", "<robot name='x'><link name='a'/><joint name='j' type='revolute'><parent link='a'/></joint></robot>");
  CHECK_THROWS_AS(phri::ReadUrdf(dir + "/x.urdf", "a", "b"), phri::ParseError);
}
