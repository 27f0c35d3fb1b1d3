#include "msk/path/moment_arm.hpp"

#include <cmath>

#include "msk/model/path_point.hpp"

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

// ws.q = q with its couplers applied, and the bodies there.
void AtPose(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q, PathWorkspace& ws) {
  ws.q = q;
  ApplyCouplers(model, ws.q);
  CalcBodyPoses(model, ws.kinematics, ws.q);
}

// The lengths of all paths at the pose in ws.kinematics and their topologies; each(m, length)
// right after path m's evaluation, while ws.path holds its nodes. With `steps` (moment-arm
// steps follow), the wraps and ellipsoid fans they solved too (ws.pose_wraps, ws.pose_fans).
template <class Each>
void PoseLengths(const Model& model, const std::vector<const PathDescription*>& paths, PathWorkspace& ws, bool local, bool steps, Each&& each) {
  const size_t np = paths.size();
  if (ws.hints.size() < np) ws.hints.resize(np);
  ws.topology.resize(np);
  if (steps) {
    ws.pose_wraps.clear();
    ws.pose_fans.clear();
    ws.pose_wraps_begin.resize(np + 1);
    ws.path.record = &ws.pose_wraps;
    ws.path.record_fans = &ws.pose_fans;
  }
  for (size_t m = 0; m < np; ++m) {
    if (steps) ws.pose_wraps_begin[m] = ws.pose_wraps.size();
    const double L = CalcPathLength(model, *paths[m], ws.kinematics, ws.q, ws.path, ws.convention, nullptr, &ws.hints[m], local);
    ws.topology[m] = Topology(ws.path.nodes);
    each(m, L);
  }
  ws.path.record = nullptr;
  ws.path.record_fans = nullptr;
  if (!steps) return;
  ws.pose_wraps_begin[np] = ws.pose_wraps.size();
  // Headroom: a later pose solving up to a quarter more wraps than this one allocates nothing.
  if (4 * ws.pose_wraps.capacity() < 5 * ws.pose_wraps.size()) ws.pose_wraps.reserve(2 * ws.pose_wraps.size());
  if (4 * ws.pose_fans.capacity() < 5 * ws.pose_fans.size()) ws.pose_fans.reserve(2 * ws.pose_fans.size());
}

// Lengths (and topologies) of the paths flagged in `which` at q, which already has its couplers
// applied: a step about the pose, reusing the pose's wraps over segments that moved rigidly.
void LengthsAt(const Model& model, const std::vector<const PathDescription*>& paths, const char* which,
               const Eigen::VectorXd& q, PathWorkspace& ws, Eigen::VectorXd& out, std::vector<std::uint64_t>& topology) {
  CalcBodyPosesNear(model, ws.kinematics, q, ws.pose_X_GB, ws.q);  // only the bodies the step moved
  for (size_t m = 0; m < paths.size(); ++m) {
    if (!which[m]) continue;
    ws.path.pose = ws.pose_wraps.data() + ws.pose_wraps_begin[m];
    ws.path.pose_count = ws.pose_wraps_begin[m + 1] - ws.pose_wraps_begin[m];
    ws.path.pose_fans = ws.pose_fans.data();
    out[static_cast<Eigen::Index>(m)] = CalcPathLength(model, *paths[m], ws.kinematics, q, ws.path, ws.convention, nullptr, &ws.hints[m], true);
    topology[m] = Topology(ws.path.nodes);
  }
  ws.path.pose = nullptr;
  ws.path.pose_count = 0;
  ws.path.pose_fans = nullptr;
}


// Which paths can change length with each coordinate (model constants, PathDependsOn), kept for
// the last paths and coordinates asked for.
void UpdateDepends(const Model& model, const std::vector<const PathDescription*>& paths, const std::vector<int>& coordinates, PathWorkspace& ws);

// Central differences of the lengths of the paths flagged in ws.by_differences (their lengths
// at q in `base`, their topologies in ws.topology), written into their rows of `out`.
void Differences(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const std::vector<int>& coordinates, PathWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& base,
                 Eigen::Ref<Eigen::MatrixXd> out, double h);

// dL/dq of the path whose nodes ws.path.nodes holds, into ws.dl: the header's sum over the
// straight segments, each node's Jacobian that of its body's point (a tangent point's: the
// wrap body's) plus a moving point's R_GB ∂f/∂q. False where two successive contacts coincide
// (the segment has no direction); the caller differences that path.
bool AnalyticLengthRate(const Model& model, const PathDescription& path, PathWorkspace& ws) {
  const std::vector<PathNode>& nodes = ws.path.nodes;
  const MotionJacobianWorkspace& jac = *ws.jacobians;
  const Eigen::Index n = static_cast<Eigen::Index>(jac.independent.size());
  const Eigen::Index need = static_cast<Eigen::Index>(nodes.size()) * n;
  if (ws.node_jacobian.cols() < need) ws.node_jacobian.resize(3, need);  // grows once, to the longest path
  for (size_t k = 0; k < nodes.size(); ++k) {
    const PathNode& node = nodes[k];
    auto J = ws.node_jacobian.middleCols(static_cast<Eigen::Index>(k) * n, n);
    if (node.point < 0) {
      const int body = model.wrap_objects[static_cast<size_t>(path.wraps[static_cast<size_t>(node.wrap)].wrap_object)].body;
      CalcPointJacobian(jac, body, node.p_G, J);
      continue;
    }
    const PathPoint& p = path.points[static_cast<size_t>(node.point)];
    CalcPointJacobian(jac, p.body, node.p_G, J);
    if (p.type != PathPointType::kMoving) continue;
    // The point moves in its body: ∂p_G/∂q += R_GB (∂f_k/∂q_k) ∂q_k/∂q_ind for each component k.
    const Eigen::Matrix3d& R = ws.kinematics.X_GB[static_cast<size_t>(p.body)].linear();
    for (int axis = 0; axis < 3; ++axis) {
      const int c = p.location_coordinates[static_cast<size_t>(axis)];
      if (c < 0) continue;
      const double slope = p.location_functions[static_cast<size_t>(axis)].Derivative(ws.q[c]);
      J.noalias() += (slope * R.col(axis)) * jac.dq.row(c);
    }
  }
  ws.dl.setZero(n);
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const Eigen::Vector3d d = nodes[k + 1].p_G - nodes[k].p_G;
    const double length = d.norm();
    if (!(length > 1e-12)) return false;
    const Eigen::RowVector3d e = d.transpose() / length;
    ws.dl.noalias() += e * ws.node_jacobian.middleCols(static_cast<Eigen::Index>(k + 1) * n, n);
    ws.dl.noalias() -= e * ws.node_jacobian.middleCols(static_cast<Eigen::Index>(k) * n, n);
  }
  return true;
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
  AtPose(model, q, ws);
  PoseLengths(model, paths, ws, local, false, [&](size_t m, double L) { out[static_cast<Eigen::Index>(m)] = L; });
}

void CalcMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> out, double h) {
  ws.lengths.resize(static_cast<Eigen::Index>(paths.size()));
  CalcLengthsAndMomentArms(model, paths, q, coordinates, ws, ws.lengths, out, h);
}

void CalcLengthsAndMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::VectorXd> base,
                              Eigen::Ref<Eigen::MatrixXd> out, double h) {
  const size_t np = paths.size();
  UpdateDepends(model, paths, coordinates, ws);
  if (!ws.jacobians || ws.jacobians->independent != coordinates) ws.jacobians.emplace(model, coordinates);
  AtPose(model, q, ws);
  CalcMotionJacobians(model, ws.kinematics, ws.q, *ws.jacobians);
  ws.by_differences.assign(np, 0);
  bool any_differenced = false;
  PoseLengths(model, paths, ws, false, true, [&](size_t m, double L) {
    const Eigen::Index k = static_cast<Eigen::Index>(m);
    base[k] = L;
    bool wraps = false;
    for (const PathNode& node : ws.path.nodes) wraps = wraps || node.point < 0;
    if (wraps || !AnalyticLengthRate(model, *paths[m], ws)) {
      ws.by_differences[m] = 1;
      any_differenced = true;
      return;
    }
    for (size_t c = 0; c < coordinates.size(); ++c)
      out(k, static_cast<Eigen::Index>(c)) = ws.depends[c * np + m] ? -ws.dl[static_cast<Eigen::Index>(c)] : 0.0;  // r = −dL/dq
  });
  if (any_differenced) Differences(model, paths, q, coordinates, ws, base, out, h);
}

void CalcLengthsAndMomentArmsByDifferences(const Model& model, const std::vector<const PathDescription*>& paths,
                                           const Eigen::Ref<const Eigen::VectorXd>& q, const std::vector<int>& coordinates, PathWorkspace& ws,
                                           Eigen::Ref<Eigen::VectorXd> base, Eigen::Ref<Eigen::MatrixXd> out, double h) {
  UpdateDepends(model, paths, coordinates, ws);
  AtPose(model, q, ws);  // a full search at the pose; the steps then search near it
  PoseLengths(model, paths, ws, false, true, [&](size_t m, double L) { base[static_cast<Eigen::Index>(m)] = L; });
  ws.by_differences.assign(paths.size(), 1);
  Differences(model, paths, q, coordinates, ws, base, out, h);
}

namespace {

void UpdateDepends(const Model& model, const std::vector<const PathDescription*>& paths, const std::vector<int>& coordinates, PathWorkspace& ws) {
  // A path whose every point and surface moves rigidly with a coordinate (or none does) keeps
  // its length: its moment arm is exactly zero and its lengths need no evaluation.
  if (ws.depends_paths == paths && ws.depends_coordinates == coordinates) return;
  const size_t np = paths.size();
  ws.depends.assign(coordinates.size() * np, 0);
  for (size_t c = 0; c < coordinates.size(); ++c) {
    const std::vector<int> moves = CoordinateMovesBodies(model, coordinates[c]);
    for (size_t k = 0; k < np; ++k) ws.depends[c * np + k] = PathDependsOn(model, *paths[k], moves);
  }
  ws.depends_paths = paths;
  ws.depends_coordinates = coordinates;
}

void Differences(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const std::vector<int>& coordinates, PathWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& base,
                 Eigen::Ref<Eigen::MatrixXd> out, double h) {
  const Eigen::Index m = static_cast<Eigen::Index>(paths.size());
  const size_t np = paths.size();
  ws.plus.resize(m);
  ws.minus.resize(m);
  ws.topology_at_q = ws.topology;
  ws.topology_plus = ws.topology;
  ws.topology_minus = ws.topology;
  ws.step_paths.resize(np);
  ws.pose_X_GB = ws.kinematics.X_GB;  // the bodies at q (PoseLengths left them): where the steps start
  const std::vector<std::uint64_t>& topo = ws.topology_at_q;
  for (size_t c = 0; c < coordinates.size(); ++c) {
    const int i = coordinates[c];
    // The differenced paths that can change length with this coordinate; the others' rows are
    // exactly zero, and a coordinate none of them follows costs no evaluation.
    bool any = false;
    for (size_t k = 0; k < np; ++k) {
      ws.step_paths[k] = ws.by_differences[k] && ws.depends[c * np + k];
      any = any || ws.step_paths[k];
      if (ws.by_differences[k] && !ws.step_paths[k]) out(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = 0.0;
    }
    if (!any) continue;
    const char* which = ws.step_paths.data();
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
      if (!which[u]) continue;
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

}  // namespace

}  // namespace msk
