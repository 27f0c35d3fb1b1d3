#include "msk/model/motion_jacobian.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "msk/model/coupler_jacobian.hpp"

namespace msk {

MotionJacobianWorkspace::MotionJacobianWorkspace(const Model& m, std::vector<int> ind)
    : model(&m),
      independent(std::move(ind)),
      dq(m.num_coordinates(), static_cast<Eigen::Index>(independent.size())),
      omega(m.joints.size(), Jacobian3::Zero(3, static_cast<Eigen::Index>(independent.size()))),
      velocity(m.joints.size(), Jacobian3::Zero(3, static_cast<Eigen::Index>(independent.size()))),
      origin(m.joints.size(), Eigen::Vector3d::Zero()),
      W(m.bodies.size(), Jacobian3::Zero(3, static_cast<Eigen::Index>(independent.size()))),
      U(m.bodies.size(), Jacobian3::Zero(3, static_cast<Eigen::Index>(independent.size()))),
      scratch(Jacobian3::Zero(3, static_cast<Eigen::Index>(independent.size()))) {
  column_of.assign(static_cast<size_t>(m.num_coordinates()), -1);
  for (size_t k = 0; k < independent.size(); ++k) {
    const int c = independent[k];
    if (c < 0 || c >= m.num_coordinates()) throw std::invalid_argument("motion Jacobian: coordinate index " + std::to_string(c) + " out of range");
    column_of[static_cast<size_t>(c)] = static_cast<int>(k);
  }
}

namespace {
// out += a × B column by column (a fixed, B 3 x n).
template <typename Out>
void AddCross(const Eigen::Vector3d& a, const Jacobian3& B, Out&& out, double sign) {
  out.row(0) += sign * (a.y() * B.row(2) - a.z() * B.row(1));
  out.row(1) += sign * (a.z() * B.row(0) - a.x() * B.row(2));
  out.row(2) += sign * (a.x() * B.row(1) - a.y() * B.row(0));
}
}  // namespace

void CalcMotionJacobians(const Model& model, const KinematicsWorkspace& kin, const Eigen::Ref<const Eigen::VectorXd>& q,
                         MotionJacobianWorkspace& ws) {
  if (ws.model != &model || kin.model != &model) throw std::invalid_argument("CalcMotionJacobians: a workspace was made for another model");
  CalcCouplerJacobian(model, q, ws.independent, ws.dq);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    const Transform X_GF = kin.X_GB[static_cast<size_t>(joint.parent_body)] * joint.X_PF;
    Jacobian3& w = ws.omega[j];
    Jacobian3& v = ws.velocity[j];
    w.setZero();
    v.setZero();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // R₁…R_{k−1}
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 6; ++k) {
      const TransformAxis& a = joint.axes[static_cast<size_t>(k)];
      const double x = a.coordinate >= 0 ? q[a.coordinate] : 0.0;
      const double f = a.function.Value(x);
      if (a.coordinate >= 0) {
        // An independent coordinate's row of ∂q/∂q_ind is a unit row: one column to update.
        const int col = ws.column_of[static_cast<size_t>(a.coordinate)];
        const Eigen::Vector3d dir = k < 3 ? Eigen::Vector3d(R * a.axis) : a.axis;
        Jacobian3& out = k < 3 ? w : v;
        if (col >= 0) out.col(col) += dir * a.function.Derivative(x);
        else out.noalias() += dir * (a.function.Derivative(x) * ws.dq.row(a.coordinate));
      }
      if (k < 3) {
        if (f != 0.0) R = R * Eigen::AngleAxisd(f, a.axis).toRotationMatrix();
      } else {
        p += f * a.axis;
      }
    }
    // Into ground, through a scratch matrix (an aliased product would allocate a temporary).
    ws.scratch.noalias() = X_GF.linear() * w;
    w.swap(ws.scratch);
    ws.scratch.noalias() = X_GF.linear() * v;
    v.swap(ws.scratch);
    ws.origin[j] = X_GF * p;
    // The child's sums: its parent's plus this joint's (joints are ordered parent first).
    const size_t child = static_cast<size_t>(joint.child_body), parent = static_cast<size_t>(joint.parent_body);
    ws.W[child] = ws.W[parent] + w;
    ws.U[child] = ws.U[parent] + v;
    AddCross(ws.origin[j], w, ws.U[child], 1.0);  // − ω × o = o × ω
  }
}

void CalcPointJacobian(const MotionJacobianWorkspace& ws, int body, const Eigen::Vector3d& p_G, Eigen::Ref<Eigen::Matrix3Xd> J) {
  J = ws.U[static_cast<size_t>(body)];
  AddCross(p_G, ws.W[static_cast<size_t>(body)], J, -1.0);  // + W × p = − p × W
}

}  // namespace msk
