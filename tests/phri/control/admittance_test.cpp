#include "phri/control/admittance.hpp"

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"
#include "support/paths.hpp"

namespace {

const phri::RobotModel& Sawyer() {
  static const phri::RobotModel m = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  return m;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> Jacobian(const Eigen::VectorXd& q) {
  phri::RobotWorkspace ws(Sawyer());
  phri::CalcRobotKinematics(Sawyer(), ws, q);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  phri::CalcEndpointJacobian(Sawyer(), ws, J);
  return J;
}

phri::Vector6d Force(double fx, double fy, double fz) { return (phri::Vector6d() << fx, fy, fz, 0, 0, 0).finished(); }

}  // namespace

TEST_CASE("admittance: a constant force gives the commanded endpoint velocity up to the damping error") {
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.0, -0.9, 0.0, 1.8, 0.0, 0.6, 0.0).finished();
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J = Jacobian(q);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU);
  const Eigen::VectorXd sigma = svd.singularValues();
  INFO("singular values " << sigma.transpose());
  REQUIRE(sigma.minCoeff() > 0.2);  // away from singularities
  phri::AdmittanceParameters p;
  phri::AdmittanceController c(Sawyer(), p);
  const phri::Vector6d F = Force(4, -2, 1);
  Eigen::VectorXd qdot(7), qn(7);
  const phri::AdmittanceStep info = c.Step(q, F, qdot, qn);
  CHECK_FALSE(info.velocity_limited);
  CHECK_FALSE(info.position_limited);
  // eq 3.1: ẋ = K_a F = 0.025 (4, −2, 1) m/s.
  const phri::Vector6d xd = p.gain * F;
  CHECK((c.desired_twist() - xd).norm() < 1e-15);
  CHECK(xd[0] == Approx(0.1));
  // With J = U Σ Vᵀ, J J* = U diag(σ²/(σ² + λ²)) Uᵀ: the achieved twist, exactly.
  const double l2 = p.lambda * p.lambda;
  const Eigen::VectorXd gain = sigma.array().square() / (sigma.array().square() + l2);
  const phri::Vector6d expected = svd.matrixU() * gain.asDiagonal() * svd.matrixU().transpose() * xd;
  CHECK((J * qdot - expected).norm() < 1e-14);
  CHECK((c.achieved_twist() - expected).norm() < 1e-14);
  // ... so its error is bounded by λ²/(σ_min² + λ²) of the command.
  const double bound = l2 / (sigma.minCoeff() * sigma.minCoeff() + l2) * xd.norm();
  INFO("endpoint velocity error " << (J * qdot - xd).norm() << " m/s, bound " << bound);
  CHECK((J * qdot - xd).norm() <= bound);
  CHECK((qn - (q + p.dt * qdot)).norm() < 1e-15);
}

TEST_CASE("admittance: near the stretched-out singularity joint speeds stay bounded by |xdot|/(2 lambda)") {
  // q = 0 stretches Sawyer's arm out: the Jacobian loses rank.
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jacobian(q0));
  INFO("smallest singular value at q = 0: " << svd.singularValues().minCoeff());
  REQUIRE(svd.singularValues().minCoeff() < 1e-3);
  phri::AdmittanceParameters p;
  p.velocity_fraction = 1e6;  // test the damping alone, not the velocity limits
  phri::AdmittanceController c(Sawyer(), p);
  Eigen::VectorXd qdot(7), qn(7);
  for (const phri::Vector6d& F : {Force(20, 0, 0), Force(0, 0, 20), Force(-15, 10, 5)}) {
    c.Step(q0, F, qdot, qn);
    const double limit = (p.gain * F).norm() / (2 * p.lambda);
    INFO("|qdot| = " << qdot.norm() << " rad/s, bound " << limit);
    CHECK(qdot.allFinite());
    CHECK(qdot.norm() <= limit * (1 + 1e-12));
  }
  // Pushing outward along the stretched arm for 2 s: bounded, finite, and the arm stays put
  // within the reach it has.
  p.velocity_fraction = 1;
  const Eigen::MatrixXd wrenches = Force(20, 0, 0).transpose().replicate(200, 1);
  const Eigen::MatrixXd Q = phri::SimulateAdmittance(Sawyer(), p, q0, wrenches);
  CHECK(Q.allFinite());
  for (Eigen::Index k = 1; k < Q.rows(); ++k) CHECK(((Q.row(k) - Q.row(k - 1)) / p.dt).norm() <= 0.5 / (2 * p.lambda) * (1 + 1e-12));
}

TEST_CASE("admittance: no joint passes its position or velocity limit") {
  const phri::RobotModel& m = Sawyer();
  // j0 starts 0.02 rad below its upper limit; a long push with a twist drives joints onto their limits.
  Eigen::VectorXd q0 = (Eigen::VectorXd(7) << m.joints[0].upper - 0.02, -0.6, 0.2, 1.3, -0.2, 0.9, 0.3).finished();
  phri::AdmittanceParameters p;
  p.gain.diagonal() << 0.05, 0.05, 0.05, 0.2, 0.2, 0.2;
  const int steps = 300;
  Eigen::MatrixXd wrenches(steps, 6);
  for (int k = 0; k < steps; ++k) wrenches.row(k) << -10, 60, 15 * std::sin(0.05 * k), 2, 0, 3 * std::cos(0.03 * k);
  std::vector<phri::AdmittanceStep> info;
  const Eigen::MatrixXd Q = phri::SimulateAdmittance(m, p, q0, wrenches, &info);
  int position_limited = 0, velocity_limited = 0;
  for (int k = 0; k < steps; ++k) {
    position_limited += info[k].position_limited;
    velocity_limited += info[k].velocity_limited;
    for (int j = 0; j < 7; ++j) {
      CHECK(Q(k + 1, j) <= m.joints[j].upper + 1e-12);
      CHECK(Q(k + 1, j) >= m.joints[j].lower - 1e-12);
      CHECK(std::abs(Q(k + 1, j) - Q(k, j)) / p.dt <= m.joints[j].velocity_limit * (1 + 1e-12));
    }
  }
  INFO("steps at a position limit " << position_limited << ", velocity-limited " << velocity_limited);
  CHECK(position_limited > 0);
  CHECK(velocity_limited > 0);
  // Some joint was driven onto a limit and stopped exactly there.
  int on_limit = 0;
  for (int j = 0; j < 7; ++j)
    on_limit += std::abs(Q.col(j).maxCoeff() - m.joints[j].upper) < 1e-12 || std::abs(Q.col(j).minCoeff() - m.joints[j].lower) < 1e-12;
  CHECK(on_limit > 0);
}
