// phri-robot admittance: simulate the admittance controller (thesis eq 3.1–3.2) under a force
// profile and write the joint trajectory.

#include <cmath>

#include "base/core/error.hpp"
#include "commands.hpp"
#include "joint_table.hpp"
#include "phri/align/cubic_spline.hpp"
#include "phri/control/admittance.hpp"
#include "phri/io/urdf_file.hpp"

namespace phri_robot {

std::string RunAdmittance(const Inputs& in) {
  const phri::RobotModel model = phri::ReadUrdf(in.robot, in.base, in.tip);
  const int n = model.num_joints();
  Eigen::VectorXd q0(n);
  if (!in.initial.empty()) {
    if (static_cast<int>(in.initial.size()) != n)
      throw std::invalid_argument("--initial needs " + std::to_string(n) + " joint positions, got " + std::to_string(in.initial.size()));
    for (int j = 0; j < n; ++j) q0[j] = in.initial[j];
  } else {
    q0 = ReadJointColumns(in.joints, model, "").values.row(0).transpose();
  }
  for (int j = 0; j < n; ++j)
    if (model.joints[j].upper > model.joints[j].lower && (q0[j] < model.joints[j].lower || q0[j] > model.joints[j].upper))
      throw std::invalid_argument("initial " + model.joints[j].name + " = " + std::to_string(q0[j]) + " rad is outside its limits [" +
                                  std::to_string(model.joints[j].lower) + ", " + std::to_string(model.joints[j].upper) + "]");

  // The force profile, on its own clock, resampled onto the controller's (natural cubic spline).
  Samples f = ReadColumns(in.forces, {"fx", "fy", "fz"});
  if (!f.timed) throw base::ParseError(in.forces, "the force profile needs a time column (.sto/.mot)");
  RequireIncreasingTime(f);
  Eigen::MatrixXd wrench_samples = Eigen::MatrixXd::Zero(f.values.rows(), 6);
  wrench_samples.leftCols(3) = f.values;
  try {
    wrench_samples.rightCols(3) = ReadColumns(in.forces, {"tx", "ty", "tz"}).values;
  } catch (const base::ParseError&) {
    // torques are optional
  }
  const phri::NaturalCubicSpline profile(f.keys, wrench_samples);
  const int steps = static_cast<int>(std::floor((profile.end() - profile.start()) / in.dt + 1e-9));
  if (steps < 1) throw base::ParseError(in.forces, "the force profile is shorter than one control period");
  Eigen::VectorXd t(steps);
  for (int k = 0; k < steps; ++k) t[k] = profile.start() + k * in.dt;
  const Eigen::MatrixXd wrenches = profile.Sample(t);

  phri::AdmittanceParameters p;
  p.gain.setZero();
  p.gain.diagonal() << in.gain, in.gain, in.gain, in.angular_gain, in.angular_gain, in.angular_gain;
  p.lambda = in.lambda;
  p.dt = in.dt;
  p.velocity_fraction = in.velocity_fraction;
  std::vector<phri::AdmittanceStep> info;
  const Eigen::MatrixXd Q = phri::SimulateAdmittance(model, p, q0, wrenches, &info);

  Samples clock;
  clock.timed = true;
  clock.keys.resize(steps + 1);
  for (int k = 0; k <= steps; ++k) clock.keys[k] = profile.start() + k * in.dt;
  std::vector<std::string> labels;
  for (const auto& j : model.joints) labels.push_back(j.name);
  WriteSamples(in.output, clock, labels, Q, "robot_joint_states");
  int vel = 0, pos = 0;
  for (const auto& s : info) {
    vel += s.velocity_limited;
    pos += s.position_limited;
  }
  return std::to_string(steps) + " steps of " + std::to_string(in.dt) + " s; velocity-limited " + std::to_string(vel) +
         ", at a position limit " + std::to_string(pos);
}

}  // namespace phri_robot
