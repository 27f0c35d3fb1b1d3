#include "phri/handle/hand_wrench.hpp"

#include <catch2/catch.hpp>

#include "phri/core/error.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const phri::RobotModel& Sawyer() {
  static const phri::RobotModel m = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  return m;
}

phri::HandleDescription TestHandle() {
  // An off-axis, tilted sensor mount and an asymmetric handle, so that every term matters.
  phri::HandleDescription h = phri::ReadHandle(test::ProjectPath("models/sawyer/handle.json"));
  h.X_ES.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  h.X_ES.translation() = Eigen::Vector3d(0.01, -0.02, 0.035);
  h.mass_center = Eigen::Vector3d(0.012, -0.004, 0.066);
  h.inertia << 6e-4, 2e-5, -1e-5, 2e-5, 5e-4, 3e-5, -1e-5, 3e-5, 9e-5;
  h.grip_point = Eigen::Vector3d(-0.005, 0.01, 0.09);
  return h;
}

// The robot with the handle welded to its last body: the independent truth for the handle's load.
phri::RobotModel WithHandle(const phri::RobotModel& robot, const phri::HandleDescription& h) {
  phri::RobotModel m = robot;
  phri::RobotBodyInertia& b = m.bodies.back();
  const phri::Transform X_BS = m.X_BE * h.X_ES;
  const Eigen::Vector3d c2 = X_BS * h.mass_center;
  const Eigen::Matrix3d I2 = X_BS.linear() * h.inertia * X_BS.linear().transpose();
  const double mass = b.mass + h.mass;
  const Eigen::Vector3d c = (b.mass * b.mass_center + h.mass * c2) / mass;
  auto parallel = [](double mm, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mm * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  b.inertia_about_mass_center = b.inertia_about_mass_center + parallel(b.mass, b.mass_center - c) + I2 + parallel(h.mass, c2 - c);
  b.mass = mass;
  b.mass_center = c;
  return m;
}

struct Sample {
  Eigen::VectorXd q, v, a;
};

std::vector<Sample> Samples() {
  std::vector<Sample> s;
  for (int k = 0; k < 20; ++k) {
    Sample x;
    const double t = 0.3 * k;
    x.q = (Eigen::VectorXd(7) << 0.3 * std::sin(t), -0.5 + 0.3 * std::cos(1.3 * t), 0.4 * std::sin(0.7 * t), 1.2 + 0.3 * std::sin(t),
           0.5 * std::cos(t), 0.8 * std::sin(1.9 * t), std::sin(2.3 * t)).finished();
    x.v = Eigen::VectorXd::LinSpaced(7, -1.2, 1.5) * std::cos(t);
    x.a = Eigen::VectorXd::LinSpaced(7, 4.0, -3.0) * std::sin(1.7 * t);
    s.push_back(x);
  }
  return s;
}

phri::Wrench HandWrench(int k) {
  phri::Wrench w;
  w.force = Eigen::Vector3d(5 * std::sin(k), -12 + 3 * std::cos(k), 7);
  w.torque = Eigen::Vector3d(0.2, -0.1 * k, 0.05);
  w.point = Eigen::Vector3d(0.9, 0.1, 0.3);  // any moment point; the functions shift it
  return w;
}

}  // namespace

TEST_CASE("handle: a still handle nobody holds reads its own weight") {
  const auto& robot = Sawyer();
  const phri::HandleDescription h = TestHandle();
  phri::RobotWorkspace ws(robot);
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.1, -0.4, 0.2, 1.1, -0.3, 0.7, 0.4).finished(), z = Eigen::VectorXd::Zero(7);
  const phri::FrameMotion e = phri::CalcEndpointMotion(robot, ws, q, z, z);
  const phri::HandleState s = phri::CalcHandleState(h, ws.X_WE, e);
  phri::Wrench none;
  none.point = s.X_WS * h.grip_point;
  const phri::Wrench read = phri::SensorWrenchInWorld(s, phri::SensorReadingFromHandWrench(h, s, none, robot.gravity));
  const Eigen::Vector3d weight = h.mass * robot.gravity;
  CHECK((read.force - weight).norm() < 1e-12);
  CHECK((read.torque - (s.X_WS.linear() * h.mass_center).cross(weight)).norm() < 1e-12);
}

TEST_CASE("handle: sensor reading and hand load agree with RNEA of the robot carrying the handle") {
  // External wrenches enter RNEA as τ = M a + h − Jᵀ w. Carrying the handle under the hand's
  // wrench w_h must need the same torques as the bare robot under the sensor's wrench w_S:
  // τ_with − Jᵀ w_h = τ_without − Jᵀ w_S.
  const auto& robot = Sawyer();
  const phri::HandleDescription h = TestHandle();
  const phri::RobotModel carrying = WithHandle(robot, h);
  phri::RobotWorkspace ws(robot), ws_carrying(carrying);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  double worst = 0;
  int k = 0;
  for (const Sample& x : Samples()) {
    const phri::FrameMotion e = phri::CalcEndpointMotion(robot, ws, x.q, x.v, x.a);
    const phri::HandleState s = phri::CalcHandleState(h, ws.X_WE, e);
    const phri::Wrench hand = HandWrench(k++);
    const phri::Wrench sensor = phri::SensorWrenchInWorld(s, phri::SensorReadingFromHandWrench(h, s, hand, robot.gravity));
    phri::CalcRobotKinematics(robot, ws, x.q);
    phri::CalcEndpointJacobian(robot, ws, J);
    const Eigen::Vector3d E = ws.X_WE.translation();
    auto generalized = [&](const phri::Wrench& w) {
      const phri::Wrench at_E = phri::ShiftWrench(w, E);
      phri::Vector6d f;
      f << at_E.force, at_E.torque;
      return Eigen::VectorXd(J.transpose() * f);
    };
    const Eigen::VectorXd tau_without = phri::CalcInverseDynamics(robot, ws, x.q, x.v, x.a);
    const Eigen::VectorXd tau_with = phri::CalcInverseDynamics(carrying, ws_carrying, x.q, x.v, x.a);
    worst = test::Worst(worst, (tau_with - tau_without - generalized(hand) + generalized(sensor)).cwiseAbs().maxCoeff());
  }
  INFO("worst joint-torque residual " << worst << " N m");
  CHECK(worst < 1e-10);
}

TEST_CASE("handle: round trip, known hand force on a moving handle to sensor reading and back, within 1e-9 N") {
  const auto& robot = Sawyer();
  const phri::HandleDescription h = TestHandle();
  phri::RobotWorkspace ws(robot);
  double e_force = 0, e_torque = 0;
  int k = 0;
  for (const Sample& x : Samples()) {
    const phri::FrameMotion e = phri::CalcEndpointMotion(robot, ws, x.q, x.v, x.a);
    const phri::HandleState s = phri::CalcHandleState(h, ws.X_WE, e);
    const phri::Wrench hand = HandWrench(k++);
    const phri::Vector6d reading = phri::SensorReadingFromHandWrench(h, s, hand, robot.gravity);
    const phri::Wrench back = phri::HandWrenchFromSensor(h, s, reading, robot.gravity);
    const phri::Wrench truth = phri::ShiftWrench(hand, back.point);
    e_force = test::Worst(e_force, (back.force - truth.force).norm());
    e_torque = test::Worst(e_torque, (back.torque - truth.torque).norm());
    CHECK((back.point - s.X_WS * h.grip_point).norm() < 1e-15);
    // The load on the hand is the reaction.
    const phri::Wrench load = phri::LoadOnHand(back);
    CHECK((load.force + back.force).norm() == 0);
  }
  INFO("force " << e_force << " N, torque " << e_torque << " N m");
  CHECK(e_force < 1e-9);
  CHECK(e_torque < 1e-9);
}

TEST_CASE("handle file: the bundled description reads, and bad ones are rejected with the file and the field") {
  const phri::HandleDescription h = phri::ReadHandle(test::ProjectPath("models/sawyer/handle.json"));
  CHECK(h.mass == Approx(0.38));
  CHECK(h.grip_point.z() == Approx(0.08));
  CHECK(h.inertia(0, 0) == Approx(4.94e-4));
  const std::string dir = test::ScratchDir("handle_file");
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    const std::string path = dir + "/bad.json";
    test::WriteText(path, text);
    try {
      phri::ReadHandle(path);
      FAIL("no error for: " << text);
    } catch (const phri::ParseError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find("bad.json") != std::string::npos);
      CHECK(std::string(e.what()).find(needle) != std::string::npos);
    }
  };
  const std::string good_tail =
      R"("mass": 0.3, "mass_center": [0,0,0.05], "grip_point": [0,0,0.08],
         "inertia": {"ixx": 1e-4, "iyy": 1e-4, "izz": 1e-5, "ixy": 0, "ixz": 0, "iyz": 0}})";
  expect_error("{\n  \"mass\": 0.3,\n  oops\n}", ":3:");
  expect_error(R"({"sensor_in_endpoint": {"xyz": [0,0], "rpy": [0,0,0]}, )" + good_tail, "sensor_in_endpoint.xyz");
  expect_error(R"({"sensor_in_endpoint": {"xyz": [0,0,0]}, )" + good_tail, "sensor_in_endpoint.rpy");
  expect_error(R"({"sensor_in_endpoint": {"xyz": [0,0,0], "rpy": [0,0,0]}, "mass": -1, "mass_center": [0,0,0], "grip_point": [0,0,0],
                 "inertia": {"ixx": 1, "iyy": 1, "izz": 1, "ixy": 0, "ixz": 0, "iyz": 0}})",
               "mass");
  expect_error(R"({"sensor_in_endpoint": {"xyz": [0,0,0], "rpy": [0,0,0]}, "mass": 1, "mass_center": [0,0,0], "grip_point": [0,0,0],
                 "inertia": {"ixx": 1, "iyy": 1, "izz": 5, "ixy": 0, "ixz": 0, "iyz": 0}})",
               "not a physical inertia");
}
