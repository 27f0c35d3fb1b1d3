#pragma once
/// @file
/// Moment arms (docs/requirements.md §2, Sherman, Seth & Delp 2013 "What is a moment arm?"): the generalized
/// force a unit tension along the path exerts on an independent coordinate once the coupler
/// constraints have been projected out. By virtual work that is r_i = −dL/dq_i with every
/// dependent coordinate following its coupler — the definition static optimisation needs.
///
/// Computed analytically where the path's length is an explicit function of its contacts —
/// a path of points with no wrap active at the pose (docs/moment_arms.md, "Analytic moment
/// arms"): L = Σ_s |p_{s+1} − p_s| gives
///   dL/dq = Σ_s e_sᵀ (∂p_{s+1}/∂q − ∂p_s/∂q),   e_s = (p_{s+1} − p_s)/|p_{s+1} − p_s|,
/// with ∂p/∂q the point's motion Jacobian (model/motion_jacobian.hpp) plus, for a moving point,
/// R_GB ∂f/∂q. A wrapped path's tangent points move with the pose, and they move its length to
/// first order: OpenSim's placements are not shortest (its ellipsoid plane through c1, its torus
/// search, its cylinder slide) and our shortest-path searches stop at a tolerance (measured:
/// the frozen-contact rate misses −dL/dq by up to 4e-5 m on arm26, 5e-6 m on Rajagopal 2016).
/// Wrapped paths therefore keep central differences (h = 1e-6 rad or m) of the path length,
/// one-sided across a switch (below).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"
#include "msk/model/motion_jacobian.hpp"
#include "msk/path/geometry_path.hpp"

namespace msk {

/// Per-thread scratch of the path computations.
struct PathWorkspace {
  /// Paths wrapped by the model's convention (Model::path_convention), or by `convention`.
  explicit PathWorkspace(const Model& model) : PathWorkspace(model, model.path_convention) {}
  PathWorkspace(const Model& model, PathConvention convention) : kinematics(model), convention(convention) {}
  KinematicsWorkspace kinematics;
  PathConvention convention;
  PathScratch path;  ///< one path evaluation's buffers (its nodes: path.nodes)
  Eigen::VectorXd q;
  std::vector<Transform> pose_X_GB;          ///< the bodies at q, which moment-arm steps start from
  std::vector<std::vector<WrapHint>> hints;  ///< per path (by position in the list)
  std::vector<std::uint64_t> topology;        ///< per path: which points and wraps the last evaluation used
  // Moment-arm scratch, sized once: lengths at q ± h, their topologies, and which paths can
  // change length with each coordinate (model constants, kept for the last paths/coordinates).
  Eigen::VectorXd lengths, plus, minus, q_step;
  std::vector<std::uint64_t> topology_at_q, topology_plus, topology_minus;
  std::vector<const PathDescription*> depends_paths;
  std::vector<int> depends_coordinates;
  std::vector<char> depends;  ///< coordinate-major: depends[c * paths + k]
  // Analytic moment arms: the motion Jacobians in the last coordinates, each node's Jacobian,
  // and which paths of the last call were left to differences.
  std::optional<MotionJacobianWorkspace> jacobians;
  Eigen::Matrix3Xd node_jacobian;  ///< 3 x (nodes · coordinates), node-major
  Eigen::RowVectorXd dl;           ///< one path's dL/dq
  std::vector<char> by_differences;
  std::vector<char> step_paths;  ///< the differenced paths a coordinate's steps evaluate
  /// The wraps the evaluations at the last moment arms' pose solved (OpenSim's rules), path m's from
  /// pose_wraps_begin[m] to pose_wraps_begin[m + 1], which the steps about that pose reuse
  /// where a segment moved rigidly with its surface. One buffer with headroom (a quarter more than
  /// its use), so that a later pose that solves a few more wraps allocates nothing.
  std::vector<PathScratch::Solved> pose_wraps;
  std::vector<size_t> pose_wraps_begin;
  std::vector<EllipsoidFan> pose_fans;  ///< the fans of the pose's OpenSim ellipsoid wraps (Solved::fan)
};

/// How a coordinate moves the bodies, directly or through the couplers that derive other
/// coordinates from it: entries [0, num_bodies) tag each body with the deepest joint on its way
/// to ground that the coordinate drives (joint index + 1, 0 for none), so bodies with equal tags
/// move rigidly together; the num_coordinates entries after them flag the coordinate and its
/// (transitively) dependent coordinates.
std::vector<int> CoordinateMovesBodies(const Model& model, int coordinate);
/// Whether the path's length can change with that coordinate: its points and surfaces are not
/// all on bodies with one tag, or a moving/conditional point follows the coordinate. Otherwise
/// the whole path moves rigidly (or not at all) and its moment arm is exactly zero.
bool PathDependsOn(const Model& model, const PathDescription& path, const std::vector<int>& moves);

/// Lengths of the given paths at q (couplers applied to q first). out: one per path.
void CalcPathLengths(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                     PathWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out, bool local = false);

/// Moment arms (paths x coordinates) about `coordinates` (independent ones) at q. Where a
/// conditional point or a wrap switches within ±h the path changes topology and its length
/// jumps; the difference is then taken one-sided, on the side that keeps the pose's topology.
void CalcMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> out, double h = 1e-6);

/// Both at once (the lengths at q come with the moment arms): what a frame of static
/// optimisation or a muscle analysis needs. Analytic where the file comment says, central
/// differences of step h elsewhere; ws.by_differences tells which paths were differenced. The
/// steps take from the pose the wraps over segments that moved rigidly with their surface, and
/// OpenSim's ellipsoid fans to first order (docs/moment_arms.md, "Central differences").
void CalcLengthsAndMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::VectorXd> lengths,
                              Eigen::Ref<Eigen::MatrixXd> out, double h = 1e-6);

/// The same by central differences for every path: the reference the analytic moment arms are
/// tested against, and a check a user can run on a model of their own.
void CalcLengthsAndMomentArmsByDifferences(const Model& model, const std::vector<const PathDescription*>& paths,
                                           const Eigen::Ref<const Eigen::VectorXd>& q, const std::vector<int>& coordinates, PathWorkspace& ws,
                                           Eigen::Ref<Eigen::VectorXd> lengths, Eigen::Ref<Eigen::MatrixXd> out, double h = 1e-6);

}  // namespace msk
