#include "msk/model/kinematics.hpp"

#include <stdexcept>

namespace msk {

KinematicsWorkspace::KinematicsWorkspace(const Model& m) : X_GB(m.bodies.size(), Transform::Identity()), moved(m.bodies.size(), 0), model(&m) {
  X_MB.reserve(m.joints.size());
  for (const Joint& j : m.joints) X_MB.push_back(j.X_BM.inverse());
}

void ApplyCouplers(const Model& model, Eigen::Ref<Eigen::VectorXd> q) {
  for (const int c : model.coupler_order) {
    const CouplerConstraint& k = model.couplers[c];
    q[k.dependent] = k.scale_factor * k.function.Value(q[k.independent]);
  }
}

namespace {
double AxisValue(const TransformAxis& a, const Eigen::Ref<const Eigen::VectorXd>& q) {
  return a.function.Value(a.coordinate >= 0 ? q[a.coordinate] : 0.0);
}
}  // namespace

Transform CalcJointTransform(const Model& model, int j, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Joint& joint = model.joints[j];
  Transform X_FM = Transform::Identity();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k) {
    const double angle = AxisValue(joint.axes[k], q);
    if (angle != 0.0) R = R * Eigen::AngleAxisd(angle, joint.axes[k].axis).toRotationMatrix();
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 3; k < 6; ++k) p += AxisValue(joint.axes[k], q) * joint.axes[k].axis;
  X_FM.linear() = R;
  X_FM.translation() = p;
  return X_FM;
}

void CalcBodyPoses(const Model& model, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (ws.model != &model) throw std::invalid_argument("CalcBodyPoses: the workspace was made for another model");
  if (q.size() != model.num_coordinates())
    throw std::invalid_argument("CalcBodyPoses: q has size " + std::to_string(q.size()) + ", expected " +
                                std::to_string(model.num_coordinates()));
  ws.X_GB[0].setIdentity();
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    // X_GB(child) = X_GB(parent) · X_PF · X_FM(q) · X_BM⁻¹
    ws.X_GB[joint.child_body] = ws.X_GB[joint.parent_body] * joint.X_PF * CalcJointTransform(model, j, q) * ws.X_MB[static_cast<size_t>(j)];
  }
}

void CalcBodyPosesNear(const Model& model, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const std::vector<Transform>& X_GB_near, const Eigen::Ref<const Eigen::VectorXd>& q_near) {
  if (ws.model != &model || X_GB_near.size() != ws.X_GB.size() || q.size() != model.num_coordinates() || q_near.size() != q.size()) {
    CalcBodyPoses(model, ws, q);  // refuses what it must refuse; nothing to start from otherwise
    return;
  }
  // Bodies are ordered parent before child (joints likewise), so a body's parent is settled
  // when its joint is reached; moved[b]: body b's pose differs from X_GB_near[b].
  std::vector<char>& moved = ws.moved;
  moved.assign(ws.X_GB.size(), 0);
  ws.X_GB[0].setIdentity();
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[static_cast<size_t>(j)];
    bool changed = moved[static_cast<size_t>(joint.parent_body)] != 0;
    for (const TransformAxis& a : joint.axes) changed = changed || (a.coordinate >= 0 && q[a.coordinate] != q_near[a.coordinate]);
    if (!changed) {
      ws.X_GB[static_cast<size_t>(joint.child_body)] = X_GB_near[static_cast<size_t>(joint.child_body)];
      continue;
    }
    moved[static_cast<size_t>(joint.child_body)] = 1;
    ws.X_GB[joint.child_body] = ws.X_GB[joint.parent_body] * joint.X_PF * CalcJointTransform(model, j, q) * ws.X_MB[static_cast<size_t>(j)];
  }
}

void CalcMarkerPositions(const Model& model, const KinematicsWorkspace& ws, Eigen::Ref<Eigen::Matrix3Xd> p_GM) {
  if (p_GM.cols() != static_cast<Eigen::Index>(model.markers.size()))
    throw std::invalid_argument("CalcMarkerPositions: output has " + std::to_string(p_GM.cols()) + " columns, expected " +
                                std::to_string(model.markers.size()));
  for (size_t k = 0; k < model.markers.size(); ++k)
    p_GM.col(static_cast<Eigen::Index>(k)) = ws.X_GB[model.markers[k].body] * model.markers[k].location;
}

}  // namespace msk
