#pragma once
/// @file
/// Forward kinematics of a Model: joint transforms from the spatial transforms, body poses in
/// ground, marker positions, and the coupler constraints that give the dependent coordinates.

#include <Eigen/Core>
#include <vector>

#include "msk/model/model.hpp"

namespace msk {

/// Per-thread scratch and results of the kinematics; sized once for its model, so that
/// per-frame calls do not allocate.
struct KinematicsWorkspace {
  explicit KinematicsWorkspace(const Model& model);
  std::vector<Transform> X_GB;  ///< pose of every body in ground, size num_bodies
  std::vector<Transform> X_MB;  ///< per joint, X_BM⁻¹ of the model (computed once)
  std::vector<char> moved;      ///< CalcBodyPosesNear's scratch, per body
  const Model* model = nullptr;
};

/// Sets every coupler-dependent coordinate of q (size nq) from its independent coordinate:
/// q_dep = scale_factor · f(q_indep).
void ApplyCouplers(const Model& model, Eigen::Ref<Eigen::VectorXd> q);

/// X_FM of joint `j` at coordinates q (size nq): rotations about the first three axes in
/// order, each about its axis carried by the rotations before it, then the translation
/// Σ f_k(q) axis_k (k = 3..5) in F.
Transform CalcJointTransform(const Model& model, int j, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Body poses X_GB for coordinates q (size nq, dependent coordinates already consistent);
/// writes ws.X_GB.
void CalcBodyPoses(const Model& model, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q);

/// CalcBodyPoses at q about poses already computed at q_near (X_GB_near, one per body): a body
/// whose joint's and ancestors' joints' coordinates are equal in both keeps its pose from
/// X_GB_near, the others are computed as CalcBodyPoses computes them. The result is CalcBodyPoses's
/// to the last bit, for the cost of the bodies that moved (a moment arm's step moves one
/// coordinate and the couplers it drives).
void CalcBodyPosesNear(const Model& model, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const std::vector<Transform>& X_GB_near, const Eigen::Ref<const Eigen::VectorXd>& q_near);

/// Marker positions in ground after CalcBodyPoses: column k of p_GM (3 x num_markers) is marker k.
void CalcMarkerPositions(const Model& model, const KinematicsWorkspace& ws, Eigen::Ref<Eigen::Matrix3Xd> p_GM);

}  // namespace msk
