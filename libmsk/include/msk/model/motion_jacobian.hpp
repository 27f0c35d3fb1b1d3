#pragma once
/// @file
/// How points of the bodies move with the independent coordinates: ∂p_G/∂q_ind, analytically.
/// Each joint moves its subtree rigidly, rotating about its child frame's origin M and
/// translating M in its parent frame F (model.hpp: X_FM = R₁(f₁)R₂(f₂)R₃(f₃), then Σ f_k a_k
/// in F). Per unit change of an independent coordinate q_c the joint contributes
///   ω_F = Σ_{k<3} (R₁…R_{k−1} a_k) f_k′ ∂q_k/∂q_c,   v_F = Σ_{k≥3} a_k f_k′ ∂q_k/∂q_c,
/// with ∂q/∂q_c through the couplers (coupler_jacobian.hpp), and a point p of a body below it
/// moves by R_GF (v_F + ω_F × (p_F − p_FM)); summing over the joints between the body and
/// ground gives the point's Jacobian. In ground, with o_j the joint's M origin, that sum is
///   ∂p/∂q = Σ_j (v_j − ω_j × o_j) + (Σ_j ω_j) × p = U_b + W_b × p,
/// so each body keeps U_b and W_b (its parent's plus its own joint's) and a point costs one
/// cross product. This replaces finite differences of the forward kinematics (2n
/// evaluations per Jacobian) with one pass over the joints.

#include <Eigen/Core>
#include <vector>

#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"

namespace msk {

/// 3 x n, each row contiguous (the cross products below work row by row).
using Jacobian3 = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

/// Per-thread scratch and results for one set of independent coordinates; sized once.
struct MotionJacobianWorkspace {
  MotionJacobianWorkspace(const Model& model, std::vector<int> independent);
  const Model* model = nullptr;
  std::vector<int> independent;           ///< model coordinate indices the Jacobians are taken in
  Eigen::MatrixXd dq;                     ///< ∂q/∂q_ind (nq x n), CalcCouplerJacobian
  std::vector<int> column_of;             ///< per coordinate: its column if it is one of `independent`, else -1
  std::vector<Jacobian3> omega;    ///< per joint: its angular velocity in ground per unit q_ind (3 x n)
  std::vector<Jacobian3> velocity; ///< per joint: velocity of its M origin relative to F, in ground (3 x n)
  std::vector<Eigen::Vector3d> origin;    ///< per joint: its M origin in ground
  std::vector<Jacobian3> W, U;
  Jacobian3 scratch;     ///< per body: Σ ω_j and Σ (v_j − ω_j × o_j) over the joints above it (3 x n)
};

/// Fills ws.dq, omega, velocity and origin at q; `kin` must hold CalcBodyPoses(q).
void CalcMotionJacobians(const Model& model, const KinematicsWorkspace& kin, const Eigen::Ref<const Eigen::VectorXd>& q,
                         MotionJacobianWorkspace& ws);

/// ∂p_G/∂q_ind (3 x n) of the point of body `body` now at p_G, after CalcMotionJacobians.
void CalcPointJacobian(const MotionJacobianWorkspace& ws, int body, const Eigen::Vector3d& p_G, Eigen::Ref<Eigen::Matrix3Xd> J);

}  // namespace msk
