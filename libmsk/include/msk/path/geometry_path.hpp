#pragma once
/// @file
/// A muscle's (or ligament's) path through the body at a pose (docs/requirements.md §2): its active points
/// (fixed, conditional on a coordinate range, or moving with coordinates), the wrap surfaces
/// applied segment by segment in the order the model lists them, and the resulting length.
/// Wrapping follows OpenSim's GeometryPath procedure so that lengths agree: for each wrap, in
/// its point range, the first segment that cuts the surface is wrapped ("mandatory"), else the
/// segment a quadrant forces around with the least added length; with two or more wraps the
/// pass repeats (up to 8 times) until the length changes by less than 0.5 mm, and if the first
/// wrap missed while a point lay inside the second, their order is swapped once.

#include <Eigen/Core>
#include <vector>

#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"
#include "msk/model/path_point.hpp"
#include "msk/path/wrap_surface.hpp"

namespace msk {

struct PathNode {
  Eigen::Vector3d p_G{0, 0, 0};
  int point = -1;           ///< index into PathDescription::points, or −1 for a wrap tangent point
  int wrap = -1;            ///< index into PathDescription::wraps for tangent points
  double surface_length = 0;  ///< on the second tangent point: length over the surface from the first
  bool second = false;        ///< the second tangent point of its wrap
  /// Where OpenSim reads the point in ground (PathConvention::kOpenSim: a tangent point keeps the
  /// location of its first read in the wrapping iteration; otherwise p_G).
  Eigen::Vector3d p_G_read{0, 0, 0};
};

/// One path evaluation's reusable buffers (per thread; PathWorkspace holds one): the nodes an
/// evaluation returns and the wrapping passes' state, so that a warm evaluation allocates nothing.
struct PathScratch {
  std::vector<PathNode> nodes;  ///< the result: the active points and tangent points in path order
  // The wrapping passes (geometry_path.cpp): the order the wraps are tried in, each one's last
  // status, where OpenSim's convention read each tangent point in ground, and the wraps already
  // solved for unmoved segment ends.
  struct Solved {
    int wrap;
    Eigen::Vector3d a, b;  ///< the segment's ends in the surface's frame
    WrapSolution solution;
    int fan = -1;  ///< an OpenSim ellipsoid's fan, recorded: its index in the fans recorded with it
  };
  std::vector<int> order;
  std::vector<WrapStatus> status;
  std::vector<Eigen::Vector3d> read_at;
  std::vector<char> read_valid;
  std::vector<Solved> solved;
  std::vector<Transform> wrap_frames;  ///< each wrap's surface frame in ground and its inverse
  /// For moment-arm steps (path/moment_arm.cpp), unset otherwise. `record`: where an
  /// evaluation under OpenSim's rules adds every wrap it solves, and `record_fans` its
  /// ellipsoids' fans (EllipsoidFan). `pose` (`pose_count` of them) and `pose_fans`: those of the
  /// pose the steps are taken about — a wrap reused for a segment whose ends have not moved in
  /// the surface's frame (a step that moves both rigidly with the surface), a fan standing in
  /// for the one over a nearby chord. An evaluation that records solves every wrap it tries;
  /// one that does not leaves OpenSim's cylinder and torus slides unmade on segments that
  /// cannot get the wrap (docs/moment_arms.md, "Which segment gets the wrap"), with the same
  /// result.
  std::vector<Solved>* record = nullptr;
  std::vector<EllipsoidFan>* record_fans = nullptr;
  const Solved* pose = nullptr;
  size_t pose_count = 0;
  const EllipsoidFan* pose_fans = nullptr;
};

/// Nodes of the path (scratch.nodes) at pose q after CalcBodyPoses(q) into ws, wrapped by
/// `convention`'s methods; returns its length.
/// `q_points`, if given, places moving path points (and decides conditional ones) at other
/// coordinates than the bodies — how a moment arm that treats every point as fixed to its body
/// (OpenSim's computeMomentArm) can be reproduced for comparison.
/// `hints` (one per wrap and segment start, resized as needed) carry search state between
/// calls; with `local` only near the stored solutions (see WrapHint).
double CalcPathLength(const Model& model, const PathDescription& path, const KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      PathScratch& scratch, PathConvention convention, const Eigen::VectorXd* q_points = nullptr, std::vector<WrapHint>* hints = nullptr,
                      bool local = false);


}  // namespace msk
