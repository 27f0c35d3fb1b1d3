// phri-robot fk | jacobian | rnea | gravity | dls over joint tables.

#include "base/core/error.hpp"
#include "commands.hpp"
#include "joint_table.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"

namespace phri_robot {

void RunKinematics(const Inputs& in, Kinematics what) {
  const phri::RobotModel model = phri::ReadUrdf(in.robot, in.base, in.tip);
  const Samples qs = ReadJointColumns(in.joints, model, "");
  const Eigen::MatrixXd& Q = qs.values;
  const int n = model.num_joints(), rows = static_cast<int>(Q.rows());
  phri::RobotWorkspace ws(model);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
  std::vector<std::string> labels;
  Eigen::MatrixXd out;
  auto same_rows = [&](const Samples& s) {
    if (s.values.rows() != rows)
      throw base::ParseError(s.file, "has " + std::to_string(s.values.rows()) + " rows; the joint positions have " + std::to_string(rows));
  };
  switch (what) {
    case Kinematics::kPose:
      labels = {"px", "py", "pz"};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) labels.push_back("R" + std::to_string(i) + std::to_string(k));
      out.resize(rows, 12);
      for (int r = 0; r < rows; ++r) {
        phri::CalcRobotKinematics(model, ws, Q.row(r).transpose());
        out.row(r).head<3>() = ws.X_WE.translation().transpose();
        for (int i = 0; i < 3; ++i) out.row(r).segment<3>(3 + 3 * i) = ws.X_WE.linear().row(i);
      }
      break;
    case Kinematics::kJacobian:
      for (int i = 0; i < 6; ++i)
        for (int k = 0; k < n; ++k) labels.push_back("J_r" + std::to_string(i) + "_c" + std::to_string(k));
      out.resize(rows, 6 * n);
      for (int r = 0; r < rows; ++r) {
        phri::CalcRobotKinematics(model, ws, Q.row(r).transpose());
        phri::CalcEndpointJacobian(model, ws, J);
        for (int i = 0; i < 6; ++i) out.row(r).segment(n * i, n) = J.row(i);
      }
      break;
    case Kinematics::kRnea:
    case Kinematics::kGravity: {
      Eigen::MatrixXd V = Eigen::MatrixXd::Zero(rows, n), A = Eigen::MatrixXd::Zero(rows, n);
      if (what == Kinematics::kRnea) {
        const Samples vs = ReadJointColumns(in.velocities, model, "v_"), as = ReadJointColumns(in.accelerations, model, "a_");
        same_rows(vs);
        same_rows(as);
        V = vs.values;
        A = as.values;
      }
      const std::string prefix = what == Kinematics::kRnea ? "tau_" : "g_";
      for (const auto& j : model.joints) labels.push_back(prefix + j.name);
      out.resize(rows, n);
      for (int r = 0; r < rows; ++r)
        out.row(r) = phri::CalcInverseDynamics(model, ws, Q.row(r).transpose(), V.row(r).transpose(), A.row(r).transpose()).transpose();
      break;
    }
    case Kinematics::kDls: {
      const Samples xs = ReadColumns(in.xdot, {"vx", "vy", "vz", "wx", "wy", "wz"});
      same_rows(xs);
      for (const auto& j : model.joints) labels.push_back("qdot_" + j.name);
      out.resize(rows, n);
      Eigen::VectorXd qdot(n);
      for (int r = 0; r < rows; ++r) {
        phri::CalcRobotKinematics(model, ws, Q.row(r).transpose());
        phri::CalcEndpointJacobian(model, ws, J);
        phri::CalcDampedLeastSquares(J, xs.values.row(r).transpose(), in.lambda, qdot);
        out.row(r) = qdot.transpose();
      }
      break;
    }
  }
  WriteSamples(in.output, qs, labels, out, "phri-robot");
}

}  // namespace phri_robot
