// phri-robot on trial-style inputs: .sto joint states and wrenches, admittance simulation and
// the hand load written as OpenSim ExternalLoads.

#include <Eigen/SVD>
#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/external_loads_file.hpp"
#include "msk/io/storage_file.hpp"
#include "phri/handle/hand_wrench.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/endpoint_motion.hpp"
#include "phri/robot/kinematics.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

namespace {

const std::string& Urdf() {
  static const std::string p = test::ProjectPath("models/sawyer/sawyer.urdf");
  return p;
}
const std::string& HandleFile() {
  static const std::string p = test::ProjectPath("models/sawyer/handle.json");
  return p;
}

// A slow reach-like joint motion with exact derivatives.
struct Motion {
  Eigen::VectorXd q0 = (Eigen::VectorXd(7) << 0.1, -0.7, 0.2, 1.5, -0.2, 0.8, 0.3).finished();
  Eigen::VectorXd A = (Eigen::VectorXd(7) << 0.25, 0.15, 0.1, -0.2, 0.1, 0.15, 0.2).finished();
  double w = 2 * M_PI * 0.4;
  Eigen::VectorXd q(double t) const { return q0 + A * std::sin(w * t); }
  Eigen::VectorXd v(double t) const { return A * w * std::cos(w * t); }
  Eigen::VectorXd a(double t) const { return -A * w * w * std::sin(w * t); }
};

phri::Wrench HandOnHandle(double t) {
  phri::Wrench h;
  h.force = Eigen::Vector3d(6 * std::sin(1.3 * t), -4 + 2 * std::cos(0.7 * t), 3 * std::sin(2.1 * t));
  h.torque = Eigen::Vector3d(0.1 * std::cos(t), 0.05, -0.08 * std::sin(t));
  return h;
}

msk::Table JointTable(const std::vector<double>& times, const Motion& m) {
  msk::Table t;
  t.name = "robot_joint_states";
  for (int j = 0; j < 7; ++j) t.labels.push_back("right_j" + std::to_string(j));
  t.time = Eigen::Map<const Eigen::VectorXd>(times.data(), static_cast<Eigen::Index>(times.size()));
  t.values.resize(t.time.size(), 7);
  for (int k = 0; k < t.num_frames(); ++k) t.values.row(k) = m.q(t.time[k]).transpose();
  return t;
}

std::vector<double> Clock(double rate, double duration) {
  std::vector<double> t;
  for (int k = 0; k <= static_cast<int>(std::round(rate * duration)); ++k) t.push_back(k / rate);
  return t;
}

}  // namespace

TEST_CASE("phri-robot hand-load: 100 Hz joints and 125 Hz readings give the hand's load as ExternalLoads for msk-id") {
  const std::string dir = test::ScratchDir("phri_hand_load");
  const phri::RobotModel robot = phri::ReadUrdf(Urdf(), "base", "right_hand");
  const phri::HandleDescription handle = phri::ReadHandle(HandleFile());
  const Motion motion;
  const double duration = 3.0;
  msk::WriteStorage(dir + "/joints.sto", JointTable(Clock(100, duration), motion));
  // The sensor, on its own 125 Hz clock, reads what the known hand wrench and the handle's
  // own weight and inertia produce.
  msk::Table w;
  w.name = "wrench";
  w.labels = {"fx", "fy", "fz", "tx", "ty", "tz"};
  const std::vector<double> tw = Clock(125, duration);
  w.time = Eigen::Map<const Eigen::VectorXd>(tw.data(), static_cast<Eigen::Index>(tw.size()));
  w.values.resize(w.time.size(), 6);
  phri::RobotWorkspace ws(robot);
  for (int k = 0; k < w.num_frames(); ++k) {
    const double t = w.time[k];
    const phri::FrameMotion e = phri::CalcEndpointMotion(robot, ws, motion.q(t), motion.v(t), motion.a(t));
    const phri::HandleState s = phri::CalcHandleState(handle, ws.X_WE, e);
    phri::Wrench h = HandOnHandle(t);
    h.point = s.X_WS * handle.grip_point;
    w.values.row(k) = phri::SensorReadingFromHandWrench(handle, s, h, robot.gravity).transpose();
  }
  msk::WriteStorage(dir + "/wrench.sto", w);
  const std::string setup = dir + "/hand_load_ExternalLoads.xml";
  const auto r = test::RunTool("phri-robot", "hand-load --robot " + Urdf() + " --handle " + HandleFile() + " --joints " + dir +
                                                 "/joints.sto --wrench " + dir + "/wrench.sto --base-in-ground 0.1 -0.2 0.3 0 0 1.5707963267948966 -o " + setup);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::ExternalLoads loads = msk::ReadExternalLoads(setup);
  REQUIRE(loads.forces.size() == 1);
  CHECK(loads.forces[0].applied_to_body == "hand");
  CHECK(loads.datafile == "hand_load.mot");
  const msk::Table data = msk::ReadStorage(msk::ResolveExternalLoadsData(setup, loads));
  REQUIRE(data.num_frames() == 301);  // every robot sample inside the sensor's span
  const auto fc = msk::ExternalLoadColumns(data, loads.forces[0].force_identifier, setup);
  const auto pc = msk::ExternalLoadColumns(data, loads.forces[0].point_identifier, setup);
  const auto tc = msk::ExternalLoadColumns(data, loads.forces[0].torque_identifier, setup);
  // Truth in ground: base at (0.1, −0.2, 0.3), yawed 90°: ground = Rz(90°) · robot + offset.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p(0.1, -0.2, 0.3);
  double e_f = 0, e_t = 0, e_p = 0;
  for (int k = 0; k < data.num_frames(); ++k) {
    const double t = data.time[k];
    if (t < 0.3 || t > duration - 0.3) continue;  // the natural spline's end conditions bend q̈ there
    phri::CalcRobotKinematics(robot, ws, motion.q(t));
    const Eigen::Vector3d grip = ws.X_WE * handle.X_ES * handle.grip_point;
    const phri::Wrench h = HandOnHandle(t);
    for (int i = 0; i < 3; ++i) {
      e_f = test::Worst(e_f, std::abs(data.values(k, fc[i]) - (-(R * h.force)[i])));  // the reaction on the hand
      e_t = test::Worst(e_t, std::abs(data.values(k, tc[i]) - (-(R * h.torque)[i])));
      e_p = test::Worst(e_p, std::abs(data.values(k, pc[i]) - (R * grip + p)[i]));
    }
  }
  INFO("force " << e_f << " N, torque " << e_t << " N m, point " << e_p << " m");
  // Spline resampling and spline derivatives of 100 Hz joint samples are the only error left.
  CHECK(e_f < 1e-4);  // measured 2.7e-5 N
  CHECK(e_t < 1e-5);  // measured 2.5e-7 N m
  CHECK(e_p < 1e-12);
}

TEST_CASE("phri-robot hand-load: bad inputs name the file, and no output appears") {
  const std::string dir = test::ScratchDir("phri_hand_load_bad");
  const Motion motion;
  msk::WriteStorage(dir + "/joints.sto", JointTable(Clock(100, 1), motion));
  test::WriteText(dir + "/wrench.sto",
                  "wrench\nversion=1\nnRows=3\nnColumns=7\ninDegrees=no\nendheader\n"
                  "time\tfx\tfy\tfz\ttx\tty\ttz\n0\t0\t0\t0\t0\t0\t0\n0.2\t0\t0\t0\t0\t0\t0\n0.1\t0\t0\t0\t0\t0\t0\n");
  const std::string args = "hand-load --robot " + Urdf() + " --handle " + HandleFile() + " --joints " + dir + "/joints.sto -o " + dir + "/out.xml";
  auto r = test::RunTool("phri-robot", args + " --wrench " + dir + "/wrench.sto");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(dir + "/wrench.sto") && Catch::Contains("time must increase"));
  test::WriteText(dir + "/short.sto", "wrench\nversion=1\nnRows=1\nnColumns=4\ninDegrees=no\nendheader\ntime\tfx\tfy\tfz\n0\t0\t0\t0\n");
  r = test::RunTool("phri-robot", args + " --wrench " + dir + "/short.sto");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no column 'tx'"));
  CHECK_FALSE(test::FileExists(dir + "/out.xml"));
  CHECK_FALSE(test::FileExists(dir + "/out.mot"));
}

TEST_CASE("phri-robot admittance and fk: a constant push moves the endpoint at K_a F, within limits") {
  const std::string dir = test::ScratchDir("phri_admittance");
  test::WriteText(dir + "/push.sto",
                  "push\nversion=1\nnRows=2\nnColumns=4\ninDegrees=no\nendheader\ntime\tfx\tfy\tfz\n0\t4\t-2\t0\n1\t4\t-2\t0\n");
  auto r = test::RunTool("phri-robot", "admittance --robot " + Urdf() + " --initial 0 -0.9 0 1.8 0 0.6 0 --gain 0.025 --forces " + dir +
                                           "/push.sto -o " + dir + "/joints.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table q = msk::ReadStorage(dir + "/joints.sto");
  REQUIRE(q.num_frames() == 101);
  CHECK(q.time[100] == Approx(1.0));
  r = test::RunTool("phri-robot", "fk --robot " + Urdf() + " --joints " + dir + "/joints.sto -o " + dir + "/endpoint.sto");
  REQUIRE(r.exit_code == 0);
  const msk::Table e = msk::ReadStorage(dir + "/endpoint.sto");
  REQUIRE(e.num_frames() == 101);
  const Eigen::Vector3d moved(e.values(100, e.GetColumn("px")) - e.values(0, e.GetColumn("px")),
                              e.values(100, e.GetColumn("py")) - e.values(0, e.GetColumn("py")),
                              e.values(100, e.GetColumn("pz")) - e.values(0, e.GetColumn("pz")));
  // Each step is exactly eq 3.1–3.2 at the step's joint positions: q_{k+1} − q_k = dt J*(q_k) K_a F;
  // the endpoint therefore moves by Σ dt J J* ẋ, which falls short of ẋ·1 s only by the damping,
  // J J* = U diag(σ²/(σ² + λ²)) Uᵀ.
  const phri::RobotModel robot = phri::ReadUrdf(Urdf(), "base", "right_hand");
  phri::RobotWorkspace ws(robot);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  const phri::Vector6d xd = (phri::Vector6d() << 0.1, -0.05, 0, 0, 0, 0).finished();
  Eigen::VectorXd qdot(7);
  Eigen::Vector3d predicted = Eigen::Vector3d::Zero();
  double step_error = 0, damping_bound = 0;
  for (int k = 0; k < 100; ++k) {
    phri::CalcRobotKinematics(robot, ws, q.values.row(k).transpose());
    phri::CalcEndpointJacobian(robot, ws, J);
    phri::CalcDampedLeastSquares(J, xd, 0.1, qdot);
    step_error = test::Worst(step_error, (q.values.row(k + 1) - q.values.row(k) - 0.01 * qdot.transpose()).cwiseAbs().maxCoeff());
    predicted += 0.01 * (J * qdot).head<3>();
    const double smin = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
    damping_bound = test::Worst(damping_bound, 0.01 / (smin * smin + 0.01));
  }
  INFO("moved " << moved.transpose() << " m, predicted " << predicted.transpose() << ", damping bound " << damping_bound);
  CHECK(step_error < 1e-12);
  CHECK((moved - predicted).norm() < 1e-3);  // explicit Euler over 100 steps of 1 cm
  CHECK((moved - xd.head<3>()).norm() <= damping_bound * xd.norm() + 1e-3);
  CHECK(moved.dot(xd.head<3>()) > 0.8 * xd.head<3>().squaredNorm());
  for (int k = 0; k < q.num_frames(); ++k)
    for (int j = 0; j < 7; ++j) {
      CHECK(q.values(k, j) <= robot.joints[j].upper);
      CHECK(q.values(k, j) >= robot.joints[j].lower);
    }
}
