// The robot's endpoint along planar (or 3-D) paths: to convergence sample by sample
// (RobotJointPath, the generated trials' robot), back through its FK (RobotEndpointPath), and
// tracked by its own controller one step per tick within its limits (TrackPlanarPath, the
// block task's hand-over). Declared in intent_evaluation.hpp and block_task_evaluation.hpp.
#include <algorithm>
#include <cmath>

#include "phri/mp/block_task_evaluation.hpp"
#include "phri/mp/intent_evaluation.hpp"
#include "phri/robot/kinematics.hpp"

namespace phri {
namespace {

// The endpoint's error twist towards `target` with the orientation R0 held (after
// CalcRobotKinematics): position error, then the rotation vector of R0 Rᵀ.
Vector6d EndpointError(const RobotWorkspace& ws, const Eigen::Vector3d& target, const Eigen::Matrix3d& R0) {
  Vector6d twist;
  twist.head<3>() = target - ws.X_WE.translation();
  const Eigen::AngleAxisd err(R0 * ws.X_WE.linear().transpose());
  twist.tail<3>() = err.angle() * err.axis();
  return twist;
}

}  // namespace

Eigen::MatrixXd RobotJointPath(const RobotModel& robot, const Eigen::VectorXd& home, const Eigen::MatrixXd& path) {
  RobotWorkspace ws(robot);
  CalcRobotKinematics(robot, ws, home);
  const Eigen::Vector3d origin = ws.X_WE.translation();
  const Eigen::Matrix3d R0 = ws.X_WE.linear();
  Eigen::VectorXd q = home, dq(robot.num_joints());
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, robot.num_joints());
  Eigen::MatrixXd out(path.rows(), robot.num_joints());
  for (Eigen::Index k = 0; k < path.rows(); ++k) {
    const Eigen::Vector3d target = origin + Eigen::Vector3d(path(k, 0), path(k, 1), path.cols() > 2 ? path(k, 2) : 0.0);
    for (int it = 0; it < 50; ++it) {  // to 1e-9 m and 1e-9 rad
      CalcRobotKinematics(robot, ws, q);
      const Vector6d twist = EndpointError(ws, target, R0);
      if (twist.norm() < 1e-9) break;
      CalcEndpointJacobian(robot, ws, J);
      CalcDampedLeastSquares(J, twist, 0.01, dq);
      q += dq;
    }
    out.row(k) = q.transpose();
  }
  return out;
}

Eigen::MatrixXd RobotEndpointPath(const RobotModel& robot, const Eigen::VectorXd& home, const Eigen::MatrixXd& joints) {
  RobotWorkspace ws(robot);
  CalcRobotKinematics(robot, ws, home);
  const Eigen::Vector3d origin = ws.X_WE.translation();
  Eigen::MatrixXd out(joints.rows(), 2);
  for (Eigen::Index k = 0; k < joints.rows(); ++k) {
    CalcRobotKinematics(robot, ws, joints.row(k).transpose());
    out.row(k) = (ws.X_WE.translation() - origin).head<2>().transpose();
  }
  return out;
}

TrackedPath TrackPlanarPath(const RobotModel& robot, const Eigen::VectorXd& q0, const Eigen::Vector3d& origin, const Eigen::Matrix3d& R0,
                            const Eigen::Ref<const Eigen::MatrixXd>& path, double rate) {
  RobotWorkspace ws(robot);
  const int n = robot.num_joints();
  Eigen::VectorXd q = q0, dq(n);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
  TrackedPath out;
  out.path.resize(path.rows(), 2);
  const double dt = 1 / rate;
  for (Eigen::Index k = 0; k < path.rows(); ++k) {
    const Eigen::Vector3d target = origin + Eigen::Vector3d(path(k, 0), path(k, 1), 0);
    CalcRobotKinematics(robot, ws, q);
    // One damped-least-squares step per tick (thesis eq 3.2), the joint speeds and positions
    // clamped to the URDF's limits.
    CalcEndpointJacobian(robot, ws, J);
    CalcDampedLeastSquares(J, EndpointError(ws, target, R0), 0.05, dq);
    for (int j = 0; j < n; ++j) {
      const RobotJoint& jt = robot.joints[static_cast<size_t>(j)];
      if (jt.velocity_limit > 0 && std::abs(dq[j]) > jt.velocity_limit * dt) {
        dq[j] = std::copysign(jt.velocity_limit * dt, dq[j]);
        out.at_limit = true;
      }
      double next = q[j] + dq[j];
      if (jt.upper > jt.lower && (next < jt.lower || next > jt.upper)) {
        next = std::clamp(next, jt.lower, jt.upper);
        out.at_limit = true;
      }
      q[j] = next;
    }
    CalcRobotKinematics(robot, ws, q);
    const Eigen::Vector3d p = ws.X_WE.translation() - origin;
    out.path.row(k) = p.head<2>().transpose();
    out.worst_error = std::max(out.worst_error, (p.head<2>() - path.row(k).transpose()).norm());
  }
  out.q = q;
  return out;
}

}  // namespace phri
