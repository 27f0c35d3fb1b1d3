// The per-sample robot, handle and control calls must not touch the heap (docs/style.md §2):
// this executable counts every heap allocation of the process while they run (support/heap_allocations.hpp).

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "phri/control/admittance.hpp"
#include "phri/handle/hand_wrench.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/endpoint_motion.hpp"
#include "phri/robot/kinematics.hpp"
#include "support/heap_allocations.hpp"
#include "support/paths.hpp"

TEST_CASE("no allocation: FK, Jacobian, DLS, RNEA, endpoint motion, hand wrench and an admittance step") {
  const phri::RobotModel m = phri::ReadUrdf(test::ProjectPath("models/sawyer/sawyer.urdf"), "base", "right_hand");
  const phri::HandleDescription h = phri::ReadHandle(test::ProjectPath("models/sawyer/handle.json"));
  phri::RobotWorkspace ws(m);
  phri::AdmittanceController controller(m, phri::AdmittanceParameters{});
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3), v = Eigen::VectorXd::Constant(7, -0.2), a = Eigen::VectorXd::Constant(7, 1.0);
  Eigen::VectorXd qdot(7), q_next(7);
  const phri::Vector6d F = (phri::Vector6d() << 3, -1, 2, 0.1, 0, 0).finished();
  double sink = 0;
  const long before = test::HeapAllocations();
  for (int k = 0; k < 100; ++k) {
    q[0] = 0.01 * k;
    phri::CalcRobotKinematics(m, ws, q);
    phri::CalcEndpointJacobian(m, ws, J);
    phri::CalcDampedLeastSquares(J, F, 0.1, qdot);
    sink += phri::CalcInverseDynamics(m, ws, q, v, a)[3];
    const phri::FrameMotion e = phri::CalcEndpointMotion(m, ws, q, v, a);
    const phri::HandleState s = phri::CalcHandleState(h, ws.X_WE, e);
    const phri::Wrench w = phri::HandWrenchFromSensor(h, s, F, m.gravity);
    sink += phri::SensorReadingFromHandWrench(h, s, w, m.gravity)[0];
    controller.Step(q, F, qdot, q_next);
    sink += q_next[2];
  }
  const long during = test::HeapAllocations() - before;
  CHECK(std::isfinite(sink));
  CHECK(during == 0);
  // The counter itself works: a heap vector (Eigen, malloc) and a std::string (operator new) are seen.
  const long check = test::HeapAllocations();
  Eigen::VectorXd heap(64);
  heap.setZero();
  CHECK(test::HeapAllocations() == check + 1);
  std::string text(100, 'x');
  CHECK(test::HeapAllocations() == check + 2);
}
