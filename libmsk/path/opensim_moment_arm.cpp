#include "msk/path/opensim_moment_arm.hpp"

#include "msk/model/coupler_jacobian.hpp"

namespace msk {
namespace {

int NodeBody(const Model& model, const PathDescription& path, const PathNode& n) {
  if (n.point >= 0) return path.points[static_cast<size_t>(n.point)].body;
  return model.wrap_objects[static_cast<size_t>(path.wraps[static_cast<size_t>(n.wrap)].wrap_object)].body;
}

bool HasMovingPoint(const PathDescription& path) {
  for (const PathPoint& p : path.points)
    if (p.type == PathPointType::kMoving) return true;
  return false;
}

}  // namespace

void AddOpenSimMovingPointOmission(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> arms) {
  bool any = false;
  for (const PathDescription* p : paths) any = any || HasMovingPoint(*p);
  if (!any) return;
  ws.q = q;
  ApplyCouplers(model, ws.q);
  CalcBodyPoses(model, ws.kinematics, ws.q);
  Eigen::MatrixXd J(model.num_coordinates(), static_cast<Eigen::Index>(coordinates.size()));
  CalcCouplerJacobian(model, ws.q, coordinates, J);
  if (ws.hints.size() < paths.size()) ws.hints.resize(paths.size());
  for (size_t m = 0; m < paths.size(); ++m) {
    const PathDescription& path = *paths[m];
    if (!HasMovingPoint(path)) continue;
    CalcPathLength(model, path, ws.kinematics, ws.q, ws.nodes, nullptr, &ws.hints[m], true);
    const std::vector<PathNode>& nodes = ws.nodes;
    for (size_t i = 0; i + 1 < nodes.size(); ++i) {
      const int b = NodeBody(model, path, nodes[i]);
      if (b != NodeBody(model, path, nodes[i + 1])) continue;  // OpenSim applies these segments in full
      for (const auto& [j, k] : {std::pair<size_t, size_t>{i, i + 1}, std::pair<size_t, size_t>{i + 1, i}}) {
        if (nodes[j].point < 0) continue;
        const PathPoint& pt = path.points[static_cast<size_t>(nodes[j].point)];
        if (pt.type != PathPointType::kMoving) continue;
        const Eigen::Vector3d d = nodes[k].p_G - nodes[j].p_G;
        if (!(d.norm() > 0)) continue;
        const Eigen::Vector3d u = d.normalized();
        for (size_t c = 0; c < coordinates.size(); ++c) {
          Eigen::Vector3d dp_B(0, 0, 0);  // ∂p/∂q_c in the body, each component through its own coordinate
          for (int a = 0; a < 3; ++a) {
            const int qc = pt.location_coordinates[static_cast<size_t>(a)];
            if (qc >= 0) dp_B[a] = pt.location_functions[static_cast<size_t>(a)].Derivative(ws.q[qc]) * J(qc, static_cast<Eigen::Index>(c));
          }
          const Eigen::Vector3d dp_G = ws.kinematics.X_GB[static_cast<size_t>(b)].linear() * dp_B;
          // r_OpenSim = −dL/dq + d|segment|/dq, the segment's change from the moving end alone.
          arms(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(c)) += -u.dot(dp_G);
        }
      }
    }
  }
}

}  // namespace msk
