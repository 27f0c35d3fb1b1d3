#include "phri/robot/endpoint_motion.hpp"

#include <catch2/catch.hpp>

#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

// A smooth joint trajectory q(t) = q0 + A sin(w t + phase), with its exact derivatives.
struct Trajectory {
  Eigen::VectorXd q0 = (Eigen::VectorXd(7) << 0.2, -0.6, 0.3, 1.4, -0.2, 0.9, 0.5).finished();
  Eigen::VectorXd A = (Eigen::VectorXd(7) << 0.3, 0.2, 0.4, 0.25, 0.5, 0.3, 0.6).finished();
  Eigen::VectorXd w = (Eigen::VectorXd(7) << 1.1, 1.7, 2.3, 0.9, 3.1, 2.0, 1.3).finished();
  Eigen::VectorXd q(double t) const { return q0 + (A.array() * (w.array() * t).sin()).matrix(); }
  Eigen::VectorXd v(double t) const { return (A.array() * w.array() * (w.array() * t).cos()).matrix(); }
  Eigen::VectorXd a(double t) const { return (-A.array() * w.array().square() * (w.array() * t).sin()).matrix(); }
};

}  // namespace

TEST_CASE("endpoint motion: velocity and acceleration equal finite differences of the forward kinematics") {
  const phri::RobotModel m = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  phri::RobotWorkspace ws(m);
  const Trajectory traj;
  const double h = 1e-5;
  double e_v = 0, e_w = 0, e_a = 0, e_alpha = 0;
  for (double t : {0.0, 0.37, 1.21, 2.5}) {
    const phri::FrameMotion mo = phri::CalcEndpointMotion(m, ws, traj.q(t), traj.v(t), traj.a(t));
    // Velocity against central differences of the pose.
    phri::CalcRobotKinematics(m, ws, traj.q(t + h));
    const phri::Transform Xp = ws.X_WE;
    phri::CalcRobotKinematics(m, ws, traj.q(t - h));
    const phri::Transform Xm = ws.X_WE;
    e_v = test::Worst(e_v, (mo.v - (Xp.translation() - Xm.translation()) / (2 * h)).norm());
    const Eigen::Matrix3d Rdot_Rt = (Xp.linear() - Xm.linear()) / (2 * h) * ws.X_WE.linear().transpose();
    const Eigen::Matrix3d W = 0.5 * (Rdot_Rt - Rdot_Rt.transpose());  // skew(ω) to O(h²)
    e_w = test::Worst(e_w, (mo.w - Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0))).norm());
    // Acceleration against central differences of the velocity.
    const phri::FrameMotion p = phri::CalcEndpointMotion(m, ws, traj.q(t + h), traj.v(t + h), traj.a(t + h));
    const phri::FrameMotion q = phri::CalcEndpointMotion(m, ws, traj.q(t - h), traj.v(t - h), traj.a(t - h));
    e_a = test::Worst(e_a, (mo.a - (p.v - q.v) / (2 * h)).norm());
    e_alpha = test::Worst(e_alpha, (mo.alpha - (p.w - q.w) / (2 * h)).norm());
  }
  INFO("velocity " << e_v << " m/s, angular velocity " << e_w << " rad/s, acceleration " << e_a << ", angular " << e_alpha);
  CHECK(e_v < 1e-8);
  CHECK(e_w < 1e-6);
  CHECK(e_a < 1e-7);
  CHECK(e_alpha < 1e-7);
}

TEST_CASE("endpoint motion: the velocity equals the Jacobian times the joint speeds") {
  const phri::RobotModel m = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  phri::RobotWorkspace ws(m);
  const Trajectory traj;
  const phri::FrameMotion mo = phri::CalcEndpointMotion(m, ws, traj.q(0.8), traj.v(0.8), traj.a(0.8));
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  phri::CalcEndpointJacobian(m, ws, J);
  const phri::Vector6d twist = J * traj.v(0.8);
  CHECK((twist.head<3>() - mo.v).norm() < 1e-14);
  CHECK((twist.tail<3>() - mo.w).norm() < 1e-14);
}
