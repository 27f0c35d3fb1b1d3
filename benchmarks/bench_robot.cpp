// Sawyer FK, endpoint Jacobian and RNEA per call. Pinocchio 4.1 measured here (Python-call
// overhead removed): FK with the endpoint frame ≈ 0.65 µs, Jacobian ≈ 0.45 µs, RNEA ≈ 1 µs.
#include <benchmark/benchmark.h>

#include "phri/control/admittance.hpp"
#include "phri/handle/hand_wrench.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/endpoint_motion.hpp"
#include "phri/robot/kinematics.hpp"

namespace {
const phri::RobotModel& Sawyer() {
  static const phri::RobotModel m = phri::ReadUrdf(std::string(MSK_SOURCE_DIR) + "/models/sawyer/sawyer.urdf", "base", "right_hand");
  return m;
}
Eigen::VectorXd Q() {
  Eigen::VectorXd q(7);
  q << 0.3, -0.8, 1.1, 1.4, -0.5, 0.9, 2.0;
  return q;
}

void BM_SawyerForwardKinematics(benchmark::State& state) {
  phri::RobotWorkspace ws(Sawyer());
  Eigen::VectorXd q = Q();
  for (auto _ : state) {
    q[0] += 1e-9;
    phri::CalcRobotKinematics(Sawyer(), ws, q);
    benchmark::DoNotOptimize(ws.X_WE.data());
  }
}
BENCHMARK(BM_SawyerForwardKinematics);

void BM_SawyerEndpointJacobian(benchmark::State& state) {
  phri::RobotWorkspace ws(Sawyer());
  phri::CalcRobotKinematics(Sawyer(), ws, Q());
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  for (auto _ : state) {
    phri::CalcEndpointJacobian(Sawyer(), ws, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_SawyerEndpointJacobian);

void BM_SawyerRnea(benchmark::State& state) {
  phri::RobotWorkspace ws(Sawyer());
  Eigen::VectorXd q = Q(), v = Eigen::VectorXd::Constant(7, 0.3), a = Eigen::VectorXd::Constant(7, -0.2);
  for (auto _ : state) {
    q[0] += 1e-9;
    benchmark::DoNotOptimize(phri::CalcInverseDynamics(Sawyer(), ws, q, v, a).data());
  }
}
BENCHMARK(BM_SawyerRnea);

void BM_SawyerAdmittanceStep(benchmark::State& state) {
  phri::AdmittanceController c(Sawyer(), phri::AdmittanceParameters{});
  Eigen::VectorXd q = Q(), qdot(7), q_next(7);
  const phri::Vector6d F = (phri::Vector6d() << 4, -2, 1, 0, 0, 0).finished();
  for (auto _ : state) {
    q[0] += 1e-9;
    c.Step(q, F, qdot, q_next);
    benchmark::DoNotOptimize(q_next.data());
  }
}
BENCHMARK(BM_SawyerAdmittanceStep);

// One hand-load sample: endpoint motion from (q, v, a), handle state, and the hand's wrench.
void BM_HandWrenchFromSensor(benchmark::State& state) {
  phri::RobotWorkspace ws(Sawyer());
  const phri::HandleDescription h = phri::ReadHandle(std::string(MSK_SOURCE_DIR) + "/models/sawyer/handle.json");
  Eigen::VectorXd q = Q(), v = Eigen::VectorXd::Constant(7, 0.3), a = Eigen::VectorXd::Constant(7, -0.2);
  const phri::Vector6d reading = (phri::Vector6d() << 1, 2, -3, 0.1, 0.2, 0.0).finished();
  for (auto _ : state) {
    q[0] += 1e-9;
    const phri::FrameMotion e = phri::CalcEndpointMotion(Sawyer(), ws, q, v, a);
    const phri::HandleState s = phri::CalcHandleState(h, ws.X_WE, e);
    benchmark::DoNotOptimize(phri::HandWrenchFromSensor(h, s, reading, Sawyer().gravity).force.data());
  }
}
BENCHMARK(BM_HandWrenchFromSensor);
}  // namespace

BENCHMARK_MAIN();
