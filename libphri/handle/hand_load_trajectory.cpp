#include "phri/handle/hand_load_trajectory.hpp"

#include <stdexcept>
#include <string>

#include "phri/align/cubic_spline.hpp"
#include "phri/assess/movement_segmentation.hpp"
#include "phri/handle/hand_wrench.hpp"
#include "phri/robot/endpoint_motion.hpp"

namespace phri {

HandLoadTrajectory CalcHandLoadTrajectory(const RobotModel& robot, const HandleDescription& handle,
                                          const Eigen::Ref<const Eigen::VectorXd>& robot_time,
                                          const Eigen::Ref<const Eigen::MatrixXd>& joints,
                                          const Eigen::Ref<const Eigen::VectorXd>& wrench_time,
                                          const Eigen::Ref<const Eigen::MatrixXd>& readings, const HandLoadOptions& options) {
  const int n = robot.num_joints();
  if (joints.cols() != n || joints.rows() != robot_time.size())
    throw std::invalid_argument("hand load: joint table must be " + std::to_string(robot_time.size()) + " x " + std::to_string(n));
  if (readings.cols() != 6 || readings.rows() != wrench_time.size())
    throw std::invalid_argument("hand load: wrench table must be " + std::to_string(wrench_time.size()) + " x 6");
  const NaturalCubicSpline q_spline(robot_time, joints);
  const NaturalCubicSpline w_spline(wrench_time, readings);

  // Robot samples inside the sensor's span; resampling never extrapolates.
  int first = 0, last = static_cast<int>(robot_time.size()) - 1;
  while (first <= last && robot_time[first] < w_spline.start()) ++first;
  while (last >= first && robot_time[last] > w_spline.end()) --last;
  if (first > last)
    throw std::invalid_argument("hand load: the robot samples [" + std::to_string(robot_time[0]) + ", " +
                                std::to_string(robot_time[robot_time.size() - 1]) + "] s do not overlap the wrench samples [" +
                                std::to_string(w_spline.start()) + ", " + std::to_string(w_spline.end()) + "] s");
  const int count = last - first + 1;
  HandLoadTrajectory out;
  out.dropped_outside_wrench = static_cast<int>(robot_time.size()) - count;
  out.time = robot_time.segment(first, count);
  out.force.resize(count, 3);
  out.point.resize(count, 3);
  out.torque.resize(count, 3);
  out.endpoint.resize(count, 3);
  out.endpoint_speed.resize(count);

  RobotWorkspace ws(robot);
  Eigen::RowVectorXd q(n), v(n), a(n), w(6);
  const Eigen::Matrix3d& R_GW = options.X_GW.linear();
  for (int k = 0; k < count; ++k) {
    const double t = out.time[k];
    q_spline.Evaluate(t, 0, q);
    q_spline.Evaluate(t, 1, v);
    q_spline.Evaluate(t, 2, a);
    w_spline.Evaluate(t, 0, w);
    const FrameMotion e = CalcEndpointMotion(robot, ws, q.transpose(), v.transpose(), a.transpose());
    const HandleState s = CalcHandleState(handle, ws.X_WE, e);
    const Wrench load = LoadOnHand(HandWrenchFromSensor(handle, s, w.transpose(), robot.gravity));
    out.force.row(k) = (R_GW * load.force).transpose();
    out.torque.row(k) = (R_GW * load.torque).transpose();
    out.point.row(k) = (options.X_GW * load.point).transpose();
    out.endpoint.row(k) = (options.X_GW * ws.X_WE.translation()).transpose();
    out.endpoint_speed[k] = e.v.norm();
  }
  out.first_sample = first;
  if (!options.segment) return out;

  const MovementSegment seg = SegmentMovement(out.endpoint_speed, options.start_speed, options.end_speed);
  if (!seg.found)
    throw std::invalid_argument("hand load: the endpoint never reaches " + std::to_string(options.start_speed) +
                                " m/s, so there is no movement to segment (peak " + std::to_string(out.endpoint_speed.maxCoeff()) +
                                " m/s)");
  const int keep = seg.end - seg.start + 1;
  HandLoadTrajectory cut = out;
  cut.time = out.time.segment(seg.start, keep);
  cut.force = out.force.middleRows(seg.start, keep);
  cut.point = out.point.middleRows(seg.start, keep);
  cut.torque = out.torque.middleRows(seg.start, keep);
  cut.endpoint = out.endpoint.middleRows(seg.start, keep);
  cut.endpoint_speed = out.endpoint_speed.segment(seg.start, keep);
  cut.first_sample = first + seg.start;
  return cut;
}

}  // namespace phri
