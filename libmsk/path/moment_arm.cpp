#include "msk/path/moment_arm.hpp"

#include <cmath>

namespace msk {
namespace {

// A signature of the path's make-up: its point indices and wrap indices in order.
std::uint64_t Topology(const std::vector<PathNode>& nodes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const PathNode& n : nodes) {
    h = (h ^ static_cast<std::uint64_t>(n.point + 1)) * 1099511628211ull;
    h = (h ^ static_cast<std::uint64_t>(n.wrap + 7)) * 1099511628211ull;
  }
  return h;
}

}  // namespace

void CalcPathLengths(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                     PathWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out, bool local) {
  ws.q = q;
  ApplyCouplers(model, ws.q);
  CalcBodyPoses(model, ws.kinematics, ws.q);
  if (ws.hints.size() < paths.size()) ws.hints.resize(paths.size());
  ws.topology.resize(paths.size());
  for (size_t m = 0; m < paths.size(); ++m) {
    out[static_cast<Eigen::Index>(m)] = CalcPathLength(model, *paths[m], ws.kinematics, ws.q, ws.nodes, nullptr, &ws.hints[m], local);
    ws.topology[m] = Topology(ws.nodes);
  }
}

void CalcMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> out, double h) {
  const Eigen::Index m = static_cast<Eigen::Index>(paths.size());
  Eigen::VectorXd base(m), plus(m), minus(m);
  Eigen::VectorXd qq = q;
  CalcPathLengths(model, paths, q, ws, base);  // a full search at the pose; the steps then search near it
  const std::vector<std::uint64_t> topo = ws.topology;
  for (size_t c = 0; c < coordinates.size(); ++c) {
    const int i = coordinates[c];
    qq = q;
    qq[i] += h;
    CalcPathLengths(model, paths, qq, ws, plus, true);
    const std::vector<std::uint64_t> tp = ws.topology;
    qq[i] = q[i] - h;
    CalcPathLengths(model, paths, qq, ws, minus, true);
    for (Eigen::Index k = 0; k < m; ++k) {
      const size_t u = static_cast<size_t>(k);
      const bool same_plus = tp[u] == topo[u], same_minus = ws.topology[u] == topo[u];
      const double dp = (plus[k] - base[k]) / h, dm = (base[k] - minus[k]) / h;
      double d;  // dL/dq
      if (same_plus != same_minus) d = same_plus ? dp : dm;
      else d = (plus[k] - minus[k]) / (2 * h);
      out(k, static_cast<Eigen::Index>(c)) = -d;  // r = −dL/dq
    }
  }
}

}  // namespace msk
