#include "msk/path/opensim_moment_arm.hpp"

namespace msk {
namespace {

int NodeBody(const Model& model, const PathDescription& path, const PathNode& n) {
  if (n.point >= 0) return path.points[static_cast<size_t>(n.point)].body;
  return model.wrap_objects[static_cast<size_t>(path.wraps[static_cast<size_t>(n.wrap)].wrap_object)].body;
}

// A point of the path as OpenSim's forces hold it: fixed in its body where it was at q (a
// tangent point included), or a moving point following its functions of the coordinates.
struct Contact {
  int body;
  Eigen::Vector3d p_B;
  const PathPoint* moving;  ///< null unless a MovingPathPoint
  Eigen::Vector3d u;        ///< unit direction to the next contact, as OpenSim reads the two in ground
};

// Σ u·(x_b − x_a) over the straight segments, the directions u held at their values at q, at the
// body poses in `kin` and the coordinates q. Over the segments whose ends lie on different bodies
// (`.x`) its rate is the power of a unit tension applied OpenSim's way; over every segment (`.y`)
// it is OpenSim's lengthening speed per unit coordinate speed (a moving point's motion counts on
// every segment it ends).
Eigen::Vector2d AppliedWork(const std::vector<Contact>& contacts, const KinematicsWorkspace& kin, const Eigen::VectorXd& q) {
  Eigen::Vector2d W(0, 0);
  auto at = [&](const Contact& c) {
    return Eigen::Vector3d(kin.X_GB[static_cast<size_t>(c.body)] * (c.moving ? PathPointLocation(*c.moving, q) : c.p_B));
  };
  for (size_t i = 0; i + 1 < contacts.size(); ++i) {
    const Contact &a = contacts[i], &b = contacts[i + 1];
    const double w = a.u.dot(at(b) - at(a));
    if (a.body != b.body) W.x() += w;
    W.y() += w;
  }
  return W;
}

}  // namespace

void CalcOpenSimAppliedMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> arms, double h,
                                  Eigen::MatrixXd* speed_arms) {
  ws.q = q;
  ApplyCouplers(model, ws.q);
  CalcBodyPoses(model, ws.kinematics, ws.q);
  if (ws.hints.size() < paths.size()) ws.hints.resize(paths.size());
  std::vector<std::vector<Contact>> contacts(paths.size());
  for (size_t m = 0; m < paths.size(); ++m) {
    const PathDescription& path = *paths[m];
    CalcPathLength(model, path, ws.kinematics, ws.q, ws.path, ws.convention, nullptr, &ws.hints[m], true);
    for (size_t i = 0; i < ws.path.nodes.size(); ++i) {
      const PathNode& n = ws.path.nodes[i];
      const int b = NodeBody(model, path, n);
      const PathPoint* pt = n.point >= 0 ? &path.points[static_cast<size_t>(n.point)] : nullptr;
      const Eigen::Vector3d u = i + 1 < ws.path.nodes.size() ? Eigen::Vector3d((ws.path.nodes[i + 1].p_G_read - n.p_G_read).normalized()) : Eigen::Vector3d::Zero();
      contacts[m].push_back({b, ws.kinematics.X_GB[static_cast<size_t>(b)].inverse() * n.p_G, pt && pt->type == PathPointType::kMoving ? pt : nullptr, u});
    }
  }
  // Central differences of the applied work: each coordinate (and what its couplers derive
  // from it) moves the bodies, the contacts ride along.
  Eigen::VectorXd step;
  const Eigen::Index np = static_cast<Eigen::Index>(paths.size());
  if (speed_arms) speed_arms->resize(np, static_cast<Eigen::Index>(coordinates.size()));
  Eigen::MatrixXd plus(np, 2), minus(np, 2);  // columns: applied forces, lengthening speed
  for (size_t c = 0; c < coordinates.size(); ++c) {
    for (const double s : {+h, -h}) {
      step = q;
      step[coordinates[c]] += s;
      ApplyCouplers(model, step);
      CalcBodyPoses(model, ws.kinematics, step);
      Eigen::MatrixXd& out = s > 0 ? plus : minus;
      for (Eigen::Index m = 0; m < np; ++m) out.row(m) = AppliedWork(contacts[static_cast<size_t>(m)], ws.kinematics, step).transpose();
    }
    arms.col(static_cast<Eigen::Index>(c)) = -(plus.col(0) - minus.col(0)) / (2 * h);
    if (speed_arms) speed_arms->col(static_cast<Eigen::Index>(c)) = -(plus.col(1) - minus.col(1)) / (2 * h);
  }
}

}  // namespace msk
