#include "msk/path/moment_arm.hpp"

#include <cmath>

namespace msk {
namespace {

// One-sided slopes differing by more than this (m/rad) on a path whose make-up does not change
// within ±h mean a jump of the length inside the step (a jump J gives J/h, 0.5 m/rad for half a
// micrometre at h = 1e-6): the smooth side's slope is taken. Less is curvature (L''·h, under 1e-6)
// or a kink (a slope change, under 0.4 m/rad since moment arms are under 0.2 m), where the
// central difference is kept — the mean of the two slopes, as OpenSim's own −dL/dq takes it.
const double kJump = 0.5;

// A signature of the path's make-up: its point indices and wrap indices in order.
std::uint64_t Topology(const std::vector<PathNode>& nodes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const PathNode& n : nodes) {
    h = (h ^ static_cast<std::uint64_t>(n.point + 1)) * 1099511628211ull;
    h = (h ^ static_cast<std::uint64_t>(n.wrap + 7)) * 1099511628211ull;
  }
  return h;
}

// Lengths (and topologies) of the paths flagged in `which` at q, which already has its couplers applied.
void LengthsAt(const Model& model, const std::vector<const PathDescription*>& paths, const char* which,
               const Eigen::VectorXd& q, PathWorkspace& ws, Eigen::VectorXd& out, std::vector<std::uint64_t>& topology) {
  CalcBodyPoses(model, ws.kinematics, q);
  for (size_t m = 0; m < paths.size(); ++m) {
    if (!which[m]) continue;
    out[static_cast<Eigen::Index>(m)] = CalcPathLength(model, *paths[m], ws.kinematics, q, ws.path, ws.convention, nullptr, &ws.hints[m], true);
    topology[m] = Topology(ws.path.nodes);
  }
}

}  // namespace

std::vector<int> CoordinateMovesBodies(const Model& model, int coordinate) {
  // The coordinate and every coordinate a coupler derives from it, transitively.
  std::vector<char> driven(static_cast<size_t>(model.num_coordinates()), 0);
  driven[static_cast<size_t>(coordinate)] = 1;
  for (int pass = 0; pass < model.num_coordinates(); ++pass) {
    bool grew = false;
    for (const CouplerConstraint& c : model.couplers)
      if (driven[static_cast<size_t>(c.independent)] && !driven[static_cast<size_t>(c.dependent)]) driven[static_cast<size_t>(c.dependent)] = grew = true;
    if (!grew) break;
  }
  // Bodies that move rigidly together share a tag: the deepest joint on their way to ground that
  // the coordinate drives (+1, 0 for none). Joints are ordered parent before child.
  std::vector<int> moves(static_cast<size_t>(model.num_bodies()), 0);
  for (size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    bool d = false;
    for (const TransformAxis& a : j.axes) d = d || (a.coordinate >= 0 && driven[static_cast<size_t>(a.coordinate)]);
    for (int c : j.coordinates) d = d || driven[static_cast<size_t>(c)];
    moves[static_cast<size_t>(j.child_body)] = d ? static_cast<int>(k) + 1 : moves[static_cast<size_t>(j.parent_body)];
  }
  // Bodies keep their tag; coordinates are marked after them so that callers can test both.
  moves.insert(moves.end(), driven.begin(), driven.end());
  return moves;
}

bool PathDependsOn(const Model& model, const PathDescription& path, const std::vector<int>& moves) {
  const size_t nb = static_cast<size_t>(model.num_bodies());
  auto driven = [&](int c) { return c >= 0 && moves[nb + static_cast<size_t>(c)]; };
  int seen = -1;  // the tag of the first element; any other tag means relative motion
  auto body = [&](int b) {
    const int f = moves[static_cast<size_t>(b)];
    if (seen < 0) seen = f;
    return f != seen;
  };
  for (const PathPoint& p : path.points) {
    if (p.type == PathPointType::kConditional && driven(p.coordinate)) return true;
    if (p.type == PathPointType::kMoving)
      for (int c : p.location_coordinates)
        if (driven(c)) return true;
    if (body(p.body)) return true;
  }
  for (const PathWrap& w : path.wraps)
    if (body(model.wrap_objects[static_cast<size_t>(w.wrap_object)].body)) return true;
  return false;
}

void CalcPathLengths(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                     PathWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out, bool local) {
  ws.q = q;
  ApplyCouplers(model, ws.q);
  CalcBodyPoses(model, ws.kinematics, ws.q);
  if (ws.hints.size() < paths.size()) ws.hints.resize(paths.size());
  ws.topology.resize(paths.size());
  for (size_t m = 0; m < paths.size(); ++m) {
    out[static_cast<Eigen::Index>(m)] = CalcPathLength(model, *paths[m], ws.kinematics, ws.q, ws.path, ws.convention, nullptr, &ws.hints[m], local);
    ws.topology[m] = Topology(ws.path.nodes);
  }
}

void CalcMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> out, double h) {
  ws.lengths.resize(static_cast<Eigen::Index>(paths.size()));
  CalcLengthsAndMomentArms(model, paths, q, coordinates, ws, ws.lengths, out, h);
}

void CalcLengthsAndMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::VectorXd> base,
                              Eigen::Ref<Eigen::MatrixXd> out, double h) {
  const Eigen::Index m = static_cast<Eigen::Index>(paths.size());
  const size_t np = paths.size();
  // A path whose every point and surface moves rigidly with a coordinate (or none does) keeps
  // its length: its moment arm is exactly zero and its lengths need no evaluation.
  if (ws.depends_paths != paths || ws.depends_coordinates != coordinates) {
    ws.depends.assign(coordinates.size() * np, 0);
    for (size_t c = 0; c < coordinates.size(); ++c) {
      const std::vector<int> moves = CoordinateMovesBodies(model, coordinates[c]);
      for (size_t k = 0; k < np; ++k) ws.depends[c * np + k] = PathDependsOn(model, *paths[k], moves);
    }
    ws.depends_paths = paths;
    ws.depends_coordinates = coordinates;
  }
  ws.plus.resize(m);
  ws.minus.resize(m);
  CalcPathLengths(model, paths, q, ws, base);  // a full search at the pose; the steps then search near it
  ws.topology_at_q = ws.topology;
  ws.topology_plus = ws.topology;
  ws.topology_minus = ws.topology;
  const std::vector<std::uint64_t>& topo = ws.topology_at_q;
  for (size_t c = 0; c < coordinates.size(); ++c) {
    const int i = coordinates[c];
    const char* which = ws.depends.data() + c * np;
    ws.q_step = q;
    ws.q_step[i] += h;
    ApplyCouplers(model, ws.q_step);
    LengthsAt(model, paths, which, ws.q_step, ws, ws.plus, ws.topology_plus);
    ws.q_step = q;
    ws.q_step[i] -= h;
    ApplyCouplers(model, ws.q_step);
    LengthsAt(model, paths, which, ws.q_step, ws, ws.minus, ws.topology_minus);
    for (Eigen::Index k = 0; k < m; ++k) {
      const size_t u = static_cast<size_t>(k);
      if (!which[u]) {
        out(k, static_cast<Eigen::Index>(c)) = 0.0;
        continue;
      }
      const bool same_plus = ws.topology_plus[u] == topo[u], same_minus = ws.topology_minus[u] == topo[u];
      const double dp = (ws.plus[k] - base[k]) / h, dm = (base[k] - ws.minus[k]) / h;
      double d;  // dL/dq
      if (same_plus != same_minus) d = same_plus ? dp : dm;
      // The same make-up on both sides but the length jumps inside one of them (a wrap's search
      // landing on another solution): the one-sided difference of the smooth side.
      else if (std::abs(dp - dm) > kJump) d = std::abs(dp) < std::abs(dm) ? dp : dm;
      else d = (ws.plus[k] - ws.minus[k]) / (2 * h);
      out(k, static_cast<Eigen::Index>(c)) = -d;  // r = −dL/dq
    }
  }
}

}  // namespace msk
