#include "msk/path/geometry_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "msk/path/wrap_surface.hpp"
#include "path/internal/pending_slide.hpp"
#include "path/internal/within.hpp"

namespace msk {

namespace {

// OpenSim reads a tangent point's ground location through Point::getLocationInGround, a cache
// filled at its first read in a realization and not refreshed when a later pass of the
// multi-wrap iteration moves the point. With `emulate` the location first read stays.
// Where OpenSim's convention reads each tangent point in ground: the location of its first read
// in the wrapping iteration (PathNode::p_G_read), kept in the scratch's read_at / read_valid.
struct GroundReads {
  std::vector<Eigen::Vector3d>& at;
  std::vector<char>& valid;
  bool emulate = false;
  // Whether reading n now would fill its cache (a tangent point not read yet).
  bool WouldCache(const PathNode& n) const { return emulate && n.wrap >= 0 && !valid[2 * static_cast<size_t>(n.wrap) + (n.second ? 1 : 0)]; }
  const Eigen::Vector3d& Read(const PathNode& n) {
    if (!emulate || n.wrap < 0) return n.p_G;
    const size_t k = 2 * static_cast<size_t>(n.wrap) + (n.second ? 1 : 0);
    if (!valid[k]) {
      at[k] = n.p_G;
      valid[k] = 1;
    }
    return at[k];
  }
};

double Length(const std::vector<PathNode>& nodes, GroundReads* reads = nullptr) {
  double L = 0;
  for (size_t k = 1; k < nodes.size(); ++k) {
    const PathNode &a = nodes[k - 1], &b = nodes[k];
    if (a.wrap >= 0 && a.wrap == b.wrap) L += b.surface_length;  // over the surface
    else if (reads) L += (reads->Read(b) - reads->Read(a)).norm();
    else L += (b.p_G - a.p_G).norm();
  }
  return L;
}

// A segment end that a moment arm's step (1e-6 rad) leaves within this of where it was in the
// surface's frame has moved with the surface: a rigid step leaves it within rounding of the
// ground transforms (~1e-15 m), and a point that moves at all moves by h·(its distance from the
// axis), over 1e-12 m unless it lies within a micrometre of it (m).
constexpr double kUnmoved = 1e-12;

// The solution for wrap `wi` over a segment with ends within `tolerance` of a and b (surface frame).
const PathScratch::Solved* Find(const PathScratch::Solved* solved, size_t count, int wi, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                double tolerance) {
  for (const PathScratch::Solved* e = solved; e != solved + count; ++e)
    if (e->wrap == wi && internal::Within(e->a, a, tolerance) && internal::Within(e->b, b, tolerance)) return e;
  return nullptr;
}

// Of the solutions for wrap `wi` with a recorded fan, the one whose segment ends lie nearest a
// and b (surface frame), if any.
const PathScratch::Solved* Nearest(const PathScratch::Solved* solved, size_t count, int wi, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const PathScratch::Solved* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const PathScratch::Solved* e = solved; e != solved + count; ++e) {
    if (e->wrap != wi || e->fan < 0) continue;
    const double d = std::max((e->a - a).cwiseAbs().maxCoeff(), (e->b - b).cwiseAbs().maxCoeff());
    if (d < best_distance) best = e, best_distance = d;
  }
  return best;
}

void RemoveWrap(std::vector<PathNode>& nodes, int wrap) {
  nodes.erase(std::remove_if(nodes.begin(), nodes.end(), [&](const PathNode& n) { return n.wrap == wrap; }), nodes.end());
}

// The path's points, then OpenSim's wrapping iteration: every wrap in turn, on the segment of
// its range it wraps mandatorily or lengthens least, repeated (with two or more wraps) until a
// pass changes the length by under 0.5 mm, at most 8 passes.
double WrapPath(const Model& model, const PathDescription& path, const KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                PathScratch& scratch, std::vector<WrapHint>* hints, bool local, PathConvention convention, bool undefined_as_shortest) {
  std::vector<PathNode>& nodes = scratch.nodes;
  nodes.clear();
  for (size_t i = 0; i < path.points.size(); ++i) {
    const PathPoint& p = path.points[i];
    if (!PathPointActive(p, q)) continue;
    PathNode n;
    n.point = static_cast<int>(i);
    n.p_G = ws.X_GB[static_cast<size_t>(p.body)] * PathPointLocation(p, q);
    nodes.push_back(n);
  }
  const int W = static_cast<int>(path.wraps.size());
  for (PathNode& n : nodes) n.p_G_read = n.p_G;
  if (W == 0 || nodes.size() < 2) return Length(nodes);
  const size_t slots = static_cast<size_t>(W) * (path.points.size() + 2 * static_cast<size_t>(W));
  if (hints && hints->size() < slots) hints->resize(slots);
  std::vector<int>& order = scratch.order;
  order.resize(static_cast<size_t>(W));
  for (int i = 0; i < W; ++i) order[static_cast<size_t>(i)] = i;
  std::vector<WrapStatus>& result = scratch.status;
  result.assign(static_cast<size_t>(W), WrapStatus::kNoWrap);
  std::vector<Transform>& frames = scratch.wrap_frames;
  frames.resize(2 * static_cast<size_t>(W));
  scratch.read_at.resize(2 * static_cast<size_t>(W));
  scratch.read_valid.assign(2 * static_cast<size_t>(W), 0);
  GroundReads reads{scratch.read_at, scratch.read_valid, convention == PathConvention::kOpenSim};
  const int passes = W < 2 ? 1 : 8;
  // Under OpenSim's conventions a wrap is a function of its segment's two end points alone; a
  // later pass that meets a segment whose ends have not moved (bit for bit, in the surface's
  // frame) reuses the solution (most multi-wrap paths: their second pass repeats the first for
  // every surface but one); so does a moment arm's step, within kUnmoved, from the pose's.
  std::vector<PathScratch::Solved>& solved = scratch.solved;
  solved.clear();
  const bool reuse = convention != PathConvention::kShortest && W > 1;
  // The pose's solutions are those of OpenSim's rules proper (not the stand-ins for its NaN).
  const bool primary = convention != PathConvention::kShortest && !undefined_as_shortest;
  // OpenSim's cylinder and torus slides (pending_slide.hpp) wait until their segment is known
  // to be able to get the wrap; the pose's evaluation, which records its wraps for the steps,
  // solves them all.
  const bool defer = reuse && !scratch.record;
  internal::PendingSlide placed;
  struct Pending {
    int k;
    Eigen::Vector3d a_W, b_W;
    internal::PendingSlide placed;
    bool placed_ok;                   ///< `placed` holds the placement (a torus's tube waits unplaced until it may win)
    double bound;                     ///< at most the length the finished wrap adds
  };
  constexpr int kMaxPending = 32;  // segments a wrap may wait on; beyond, they are solved at once
  Pending pending[kMaxPending];
  double last = std::numeric_limits<double>::infinity();
  const int npoints = static_cast<int>(path.points.size());
  for (int pass = 0; pass < passes; ++pass) {
    for (int oi = 0; oi < W; ++oi) {
      const int wi = order[static_cast<size_t>(oi)];
      const PathWrap& pw = path.wraps[static_cast<size_t>(wi)];
      result[static_cast<size_t>(oi)] = WrapStatus::kNoWrap;
      RemoveWrap(nodes, wi);
      const WrapObject& obj = model.wrap_objects[static_cast<size_t>(pw.wrap_object)];
      if (!obj.active) continue;
      // The first and last active points of the wrap's range, located in the current path.
      const int w0 = pw.range_begin < 1 ? 0 : pw.range_begin - 1, w1 = pw.range_end < 1 ? npoints - 1 : pw.range_end - 1;
      int first = -1, last_pt = -1;
      for (int j = w0; j <= w1 && j < npoints; ++j)
        if (PathPointActive(path.points[static_cast<size_t>(j)], q)) {
          first = j;
          break;
        }
      for (int j = std::min(w1, npoints - 1); j >= w0; --j)
        if (PathPointActive(path.points[static_cast<size_t>(j)], q)) {
          last_pt = j;
          break;
        }
      if (first < 0 || last_pt < 0) return Length(nodes);
      int start = -1, end = -1;
      for (size_t j = 0; j < nodes.size(); ++j) {
        if (nodes[j].point == first) start = static_cast<int>(j);
        if (nodes[j].point == last_pt) end = static_cast<int>(j);
      }
      if (start < 0 || end < 0) return Length(nodes);
      // The surface's frame, once per evaluation (the bodies do not move between passes).
      if (pass == 0) {
        frames[2 * static_cast<size_t>(wi)] = ws.X_GB[static_cast<size_t>(obj.body)] * obj.X_BW;
        frames[2 * static_cast<size_t>(wi) + 1] = frames[2 * static_cast<size_t>(wi)].inverse();
      }
      const Transform &X_GW = frames[2 * static_cast<size_t>(wi)], &X_WG = frames[2 * static_cast<size_t>(wi) + 1];
      WrapSolution best;
      int best_after = -1;
      double best_change = std::numeric_limits<double>::infinity();
      int npending = 0;
      bool mandatory = false;
      // The length a wrap s on the segment after node k adds: the least wins (in path order on a tie).
      auto Compete = [&](const WrapSolution& s, int k, const PathNode& a, const PathNode& b) {
        const Eigen::Vector3d r1 = X_GW * s.r1, r2 = X_GW * s.r2;
        const Eigen::Vector3d &ga = reads.Read(a), &gb = reads.Read(b);
        const double change = (r1 - ga).norm() + s.surface_length + (gb - r2).norm() - (gb - ga).norm();
        if (change < best_change || (change == best_change && k < best_after)) {
          best_change = change;
          best = s;
          best_after = k;
        }
      };
      // A bound on what a wrap over the segment a–b adds, from one on |r1 − a| + surface + |b − r2|:
      // |r1 − ga| ≥ |r1 − a| − |a − ga| with ga where the loop reads a in ground (reads), so for b.
      auto Bound = [&](double added_at_least, const PathNode& a, const PathNode& b) {
        const Eigen::Vector3d &ga = reads.Read(a), &gb = reads.Read(b);
        return added_at_least - (a.p_G - ga).norm() - (b.p_G - gb).norm() - (gb - ga).norm();
      };
      // The solution over a segment an earlier pass solved from the same ends, or the pose's
      // over a segment that moved rigidly with the surface.
      auto Seen = [&](const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
        const PathScratch::Solved* seen = nullptr;
        if (reuse) seen = Find(solved.data(), solved.size(), wi, a_W, b_W, 0.0);
        if (!seen && primary) seen = Find(scratch.pose, scratch.pose_count, wi, a_W, b_W, kUnmoved);
        return seen;
      };
      int last_k = -1;            // the last candidate segment, whose status result[oi] keeps
      bool last_k_status = true;  // and whether result[oi] has it yet
      for (int k = start; k < end; ++k) {
        const PathNode &a = nodes[static_cast<size_t>(k)], &b = nodes[static_cast<size_t>(k + 1)];
        if (a.wrap >= 0 && b.wrap >= 0 && path.wraps[static_cast<size_t>(a.wrap)].wrap_object == path.wraps[static_cast<size_t>(b.wrap)].wrap_object)
          continue;  // the two tangent points of one surface
        WrapHint* hint = hints ? &(*hints)[static_cast<size_t>(wi) * (path.points.size() + 2 * static_cast<size_t>(W)) + static_cast<size_t>(k)] : nullptr;
        const Eigen::Vector3d a_W = X_WG * a.p_G, b_W = X_WG * b.p_G;
        last_k = k;
        last_k_status = true;
        // A torus's segment waits before its tube is placed (two searches along the segment),
        // on the bound TubeAddedPathAtLeast, wherever reading its ends in ground now fills no
        // cache (reads): a wrapped segment's are read in the loop, an unwrapped one's not.
        if (defer && obj.shape == WrapShape::kTorus && npending < kMaxPending && !reads.WouldCache(a) && !reads.WouldCache(b)) {
          const double bound = Bound(internal::TubeAddedPathAtLeast(a_W, b_W, obj.inner_radius, obj.outer_radius), a, b);
          if (!std::isnan(bound)) {
            pending[npending++] = {k, a_W, b_W, internal::Unwrapped(), false, bound};
            last_k_status = false;
            continue;
          }
        }
        const PathScratch::Solved* seen = Seen(a_W, b_W);
        WrapSolution s;
        if (seen) {
          s = seen->solution;
        } else if (defer && internal::PlaceWithPendingSlide(obj, a_W, b_W, convention, placed)) {
          // Whether a wrapped segment can get the wrap is decided after the others (below). Its
          // ends are read in ground here, where the loop reads a wrapped segment's.
          const double bound = placed.status == WrapStatus::kWrapped && npending < kMaxPending ? Bound(internal::AddedPathAtLeast(placed), a, b)
                                                                                               : std::numeric_limits<double>::quiet_NaN();
          if (!std::isnan(bound)) {
            pending[npending++] = {k, a_W, b_W, placed, true, bound};
            result[static_cast<size_t>(oi)] = WrapStatus::kWrapped;
            continue;
          }
          s = internal::FinishSlide(placed);
          solved.push_back({wi, a_W, b_W, s});
        } else {
          // An OpenSim ellipsoid's fan: recorded at the pose, stood in for by the pose's at a step.
          const bool ellipsoid = primary && obj.shape == WrapShape::kEllipsoid;
          const PathScratch::Solved* near = ellipsoid && scratch.pose_fans ? Nearest(scratch.pose, scratch.pose_count, wi, a_W, b_W) : nullptr;
          const EllipsoidFan* about = near ? &scratch.pose_fans[near->fan] : nullptr;
          int fan = -1;
          if (ellipsoid && scratch.record) {
            EllipsoidFan recorded;
            s = WrapOver(obj, a_W, b_W, hint, local, W == 1, convention, undefined_as_shortest, about, &recorded);
            if (recorded.valid) {
              fan = static_cast<int>(scratch.record_fans->size());
              scratch.record_fans->push_back(recorded);
            }
          } else {
            s = WrapOver(obj, a_W, b_W, hint, local, W == 1, convention, undefined_as_shortest, about, nullptr);
          }
          if (reuse) solved.push_back({wi, a_W, b_W, s});
          if (primary && scratch.record) scratch.record->push_back({wi, a_W, b_W, s, fan});
        }
        result[static_cast<size_t>(oi)] = s.status;
        if (s.status == WrapStatus::kMandatory) {
          best = s;
          best_after = k;
          mandatory = true;
          break;
        }
        if (s.status == WrapStatus::kWrapped) Compete(s, k, a, b);
      }
      // The waiting segments, in order of the least length their wrap can add: taken a stage
      // further (a tube placed, a slide made) while that could still be the least of all, the
      // first segment in path order winning a tie as in the loop above; the rest are never
      // solved — they cannot get the wrap. The bounds are exact arithmetic; 1e-9 m is far over
      // the rounding of coordinates under a metre. (A mandatory wrap has won outright.)
      // Placing a tube: the pose's or an earlier pass's solution if there is one, as above.
      auto Place = [&](Pending& e, const PathScratch::Solved*& seen) {
        e.placed_ok = true;
        seen = Seen(e.a_W, e.b_W);
        if (seen) return seen->solution.status;
        internal::PlaceWithPendingSlide(obj, e.a_W, e.b_W, convention, e.placed);
        return e.placed.status;
      };
      while (!mandatory && npending > 0) {
        int next = 0;
        for (int j = 1; j < npending; ++j)
          if (pending[j].bound < pending[next].bound) next = j;
        Pending& e = pending[next];
        if (e.bound - 1e-9 > best_change) break;
        const PathNode &a = nodes[static_cast<size_t>(e.k)], &b = nodes[static_cast<size_t>(e.k + 1)];
        if (!e.placed_ok) {
          const PathScratch::Solved* seen;
          const WrapStatus status = Place(e, seen);
          if (e.k == last_k) result[static_cast<size_t>(oi)] = status, last_k_status = true;
          if (seen) {
            if (status == WrapStatus::kWrapped) Compete(seen->solution, e.k, a, b);
          } else if (status == WrapStatus::kWrapped) {
            e.bound = Bound(internal::AddedPathAtLeast(e.placed), a, b);
            if (!std::isnan(e.bound)) continue;  // the slide waits in turn
            const WrapSolution s = internal::FinishSlide(e.placed);
            solved.push_back({wi, e.a_W, e.b_W, s});
            Compete(s, e.k, a, b);
          } else {
            solved.push_back({wi, e.a_W, e.b_W, internal::FinishSlide(e.placed)});
          }
        } else {
          const WrapSolution s = internal::FinishSlide(e.placed);
          solved.push_back({wi, e.a_W, e.b_W, s});
          Compete(s, e.k, a, b);
        }
        pending[next] = pending[--npending];
      }
      // OpenSim's first pass swaps the first two wraps on the first one's status (below): a last
      // segment left unplaced is placed for it.
      if (!last_k_status && pass == 0 && oi == 0 && W > 1)
        for (int j = 0; j < npending; ++j)
          if (pending[j].k == last_k && !pending[j].placed_ok) {
            const PathScratch::Solved* seen;
            result[static_cast<size_t>(oi)] = Place(pending[j], seen);
          }
      if (best_after >= 0) {
        PathNode t1, t2;
        t1.wrap = t2.wrap = wi;
        t1.p_G = X_GW * best.r1;
        t2.p_G = X_GW * best.r2;
        t2.surface_length = best.surface_length;
        t2.second = true;
        nodes.insert(nodes.begin() + best_after + 1, {t1, t2});
      }
    }
    const double L = Length(nodes, &reads);
    if (std::abs(L - last) < 0.0005) break;
    last = L;
    if (pass == 0 && W > 1 && result[0] == WrapStatus::kNoWrap && result[1] == WrapStatus::kInside) {
      std::swap(order[0], order[1]);
      RemoveWrap(nodes, 0);
    }
  }
  const double L = Length(nodes, &reads);
  for (PathNode& n : nodes) n.p_G_read = reads.Read(n);
  return L;
}

// The longest a wrapped path can sensibly be: twice the polyline through its points plus one
// and a half turns round every surface it may wrap (OpenSim's cylinder can go one and a half
// times round, SUP in MoBL-ARMS).
double PlausibleLength(const Model& model, const PathDescription& path, const std::vector<PathNode>& nodes) {
  double L = 0;
  const PathNode* last = nullptr;
  for (const PathNode& n : nodes) {
    if (n.point < 0) continue;
    if (last) L += (n.p_G - last->p_G).norm();
    last = &n;
  }
  double turns = 0;
  for (const PathWrap& w : path.wraps) {
    const WrapObject& o = model.wrap_objects[static_cast<size_t>(w.wrap_object)];
    const double size = o.shape == WrapShape::kEllipsoid ? o.dimensions.maxCoeff() : o.shape == WrapShape::kTorus ? o.outer_radius + o.inner_radius : o.radius;
    turns += 3 * M_PI * size;
  }
  return 2 * L + turns;
}

}  // namespace

double CalcPathLength(const Model& model, const PathDescription& path, const KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q_bodies,
                      PathScratch& scratch, PathConvention convention, const Eigen::VectorXd* q_points, std::vector<WrapHint>* hints,
                      bool local) {
  const Eigen::Ref<const Eigen::VectorXd> q = q_points ? Eigen::Ref<const Eigen::VectorXd>(*q_points) : q_bodies;
  const PathConvention c = convention;
  double L = WrapPath(model, path, ws, q, scratch, hints, local, c, false);
  if (c == PathConvention::kShortest) return L;
  // OpenSim's ellipsoid rule is undefined somewhere on this path (OpenSim reports NaN): the
  // shortest wrap stands in for it there, and only there, so that the length stays finite and
  // continuous while everywhere OpenSim has a length it is OpenSim's.
  if (!std::isfinite(L)) L = WrapPath(model, path, ws, q, scratch, hints, local, c, true);
  // OpenSim's rules can also run away (its ellipsoid tangent-point search, its cylinder slide:
  // TMIN at 15–98 m in the reference): a length no path could have is replaced by the shortest
  // path, a length, where OpenSim's is not one.
  if (!(L <= PlausibleLength(model, path, scratch.nodes))) L = WrapPath(model, path, ws, q, scratch, hints, local, PathConvention::kShortest, false);
  return L;
}

}  // namespace msk
