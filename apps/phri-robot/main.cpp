// phri-robot: robot-arm kinematics and dynamics over tables of joint states (SPEC §8).
// Input and output are CSV with an `id` column, one row per sample, as in
// reference/pinocchio-sawyer (q: id,<joint>...; v: id,v_<joint>...; a: id,a_<joint>...;
// xdot: id,vx,vy,vz,wx,wy,wz).

#include <string>

#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "msk/io/csv_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"

namespace {

struct Inputs {
  std::string robot, base = "base", tip = "right_hand", q, v, a, xdot, output;
  double lambda = 0.1;
};

// Joint values of a table whose columns are <prefix><joint name>, in the model's joint order.
Eigen::MatrixXd JointColumns(const msk::CsvTable& t, const phri::RobotModel& m, const std::string& prefix, const std::string& file) {
  Eigen::MatrixXd out(t.values.rows(), m.num_joints());
  for (int j = 0; j < m.num_joints(); ++j) {
    const int c = t.FindColumn(prefix + m.joints[j].name);
    if (c < 0) throw msk::ParseError(file, 1, 0, "no column '" + prefix + m.joints[j].name + "'");
    out.col(j) = t.values.col(c);
  }
  return out;
}

msk::CsvTable WithIds(const msk::CsvTable& like, std::vector<std::string> labels, const Eigen::MatrixXd& values) {
  msk::CsvTable t;
  const int id = like.FindColumn("id");
  t.labels.push_back("id");
  for (auto& l : labels) t.labels.push_back(l);
  t.values.resize(values.rows(), values.cols() + 1);
  for (Eigen::Index r = 0; r < values.rows(); ++r) t.values(r, 0) = id >= 0 ? like.values(r, id) : static_cast<double>(r);
  t.values.rightCols(values.cols()) = values;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  cli::Tool tool("phri-robot", "Robot arm kinematics and dynamics from URDF over CSV tables of joint states");
  Inputs in;
  auto& app = tool.app();
  app.require_subcommand(1);
  auto add_common = [&](CLI::App* sub, bool needs_q = true) {
    sub->add_option("--robot", in.robot, "Robot description (.urdf)")->required();
    sub->add_option("--base", in.base, "Base link")->capture_default_str();
    sub->add_option("--tip", in.tip, "Endpoint link")->capture_default_str();
    if (needs_q) sub->add_option("--joints", in.q, "Joint positions (CSV: id, <joint>...), rad")->required();
    sub->add_option("-o,--output", in.output, "Output CSV")->required();
  };
  CLI::App* fk = app.add_subcommand("fk", "Endpoint pose: id, px, py, pz, R00..R22 (row-major, world_R_tip)");
  CLI::App* jac = app.add_subcommand("jacobian", "World-aligned endpoint Jacobian, 6 x n row-major, linear rows first");
  CLI::App* rnea = app.add_subcommand("rnea", "Joint torques M(q)a + C(q,v)v + g(q)");
  CLI::App* grav = app.add_subcommand("gravity", "Gravity torques g(q)");
  CLI::App* dls = app.add_subcommand("dls", "Damped least-squares joint velocities J^T (J J^T + lambda^2 I)^-1 xdot");
  for (CLI::App* s : {fk, jac, rnea, grav, dls}) add_common(s);
  rnea->add_option("--velocities", in.v, "Joint velocities (CSV: id, v_<joint>...)")->required();
  rnea->add_option("--accelerations", in.a, "Joint accelerations (CSV: id, a_<joint>...)")->required();
  dls->add_option("--xdot", in.xdot, "Endpoint twists (CSV: id, vx, vy, vz, wx, wy, wz)")->required();
  dls->add_option("--lambda", in.lambda, "Damping")->capture_default_str();
  return tool.Run(argc, argv, [&]() {
    const phri::RobotModel model = phri::ReadUrdf(in.robot, in.base, in.tip);
    const msk::CsvTable qt = msk::ReadCsv(in.q);
    const Eigen::MatrixXd Q = JointColumns(qt, model, "", in.q);
    const int n = model.num_joints(), rows = static_cast<int>(Q.rows());
    phri::RobotWorkspace ws(model);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
    std::vector<std::string> labels;
    Eigen::MatrixXd out;
    if (fk->parsed()) {
      labels = {"px", "py", "pz"};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) labels.push_back("R" + std::to_string(i) + std::to_string(k));
      out.resize(rows, 12);
      for (int r = 0; r < rows; ++r) {
        phri::CalcRobotKinematics(model, ws, Q.row(r).transpose());
        out.row(r).head<3>() = ws.X_WE.translation().transpose();
        for (int i = 0; i < 3; ++i) out.row(r).segment<3>(3 + 3 * i) = ws.X_WE.linear().row(i);
      }
    } else if (jac->parsed()) {
      for (int i = 0; i < 6; ++i)
        for (int k = 0; k < n; ++k) labels.push_back("J_r" + std::to_string(i) + "_c" + std::to_string(k));
      out.resize(rows, 6 * n);
      for (int r = 0; r < rows; ++r) {
        phri::CalcRobotKinematics(model, ws, Q.row(r).transpose());
        phri::CalcEndpointJacobian(model, ws, J);
        for (int i = 0; i < 6; ++i) out.row(r).segment(n * i, n) = J.row(i);
      }
    } else if (rnea->parsed() || grav->parsed()) {
      Eigen::MatrixXd V = Eigen::MatrixXd::Zero(rows, n), A = Eigen::MatrixXd::Zero(rows, n);
      if (rnea->parsed()) {
        V = JointColumns(msk::ReadCsv(in.v), model, "v_", in.v);
        A = JointColumns(msk::ReadCsv(in.a), model, "a_", in.a);
        if (V.rows() != rows || A.rows() != rows)
          throw msk::ParseError(in.v, "velocities and accelerations must have as many rows as the joint positions (" +
                                          std::to_string(rows) + ")");
      }
      const std::string prefix = rnea->parsed() ? "tau_" : "g_";
      for (const auto& j : model.joints) labels.push_back(prefix + j.name);
      out.resize(rows, n);
      for (int r = 0; r < rows; ++r)
        out.row(r) = phri::CalcInverseDynamics(model, ws, Q.row(r).transpose(), V.row(r).transpose(), A.row(r).transpose()).transpose();
    } else {
      const msk::CsvTable xt = msk::ReadCsv(in.xdot);
      if (xt.values.rows() != rows) throw msk::ParseError(in.xdot, "must have " + std::to_string(rows) + " rows like the joint positions");
      Eigen::MatrixXd X(rows, 6);
      const char* names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
      for (int k = 0; k < 6; ++k) {
        const int c = xt.FindColumn(names[k]);
        if (c < 0) throw msk::ParseError(in.xdot, 1, 0, std::string("no column '") + names[k] + "'");
        X.col(k) = xt.values.col(c);
      }
      for (const auto& j : model.joints) labels.push_back("qdot_" + j.name);
      out.resize(rows, n);
      Eigen::VectorXd qdot(n);
      for (int r = 0; r < rows; ++r) {
        phri::CalcRobotKinematics(model, ws, Q.row(r).transpose());
        phri::CalcEndpointJacobian(model, ws, J);
        phri::CalcDampedLeastSquares(J, X.row(r).transpose(), in.lambda, qdot);
        out.row(r) = qdot.transpose();
      }
    }
    msk::WriteCsv(in.output, WithIds(qt, labels, out));
    return cli::kExitOk;
  });
}
