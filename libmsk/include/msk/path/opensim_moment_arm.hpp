#pragma once
/// @file
/// The moment arm OpenSim 4.6 actually applies, for reproducing its numbers.
///
/// OpenSim turns a path tension into generalized forces segment by segment
/// (GeometryPath::addInEquivalentForces): point forces on the two bodies, plus, for a
/// MovingPathPoint, the work of its motion relative to its body, (∂p/∂q)·F on its coordinate.
/// It skips every segment whose two ends lie on the same body — harmless for the point forces,
/// which cancel there, but it drops the moving point's term for that segment too. So its
/// `computeMomentArm`, and the torques its StaticOptimization balances, differ from −dL/dq by
/// exactly those terms: r_OpenSim = −dL/dq + Σ d|segment|/dq over same-body segments with a
/// moving end. Measured on MoBL-ARMS this reproduces `computeMomentArm` to ~1e-6 m where
/// −dL/dq is off by 0.2–5 mm (docs/moment_arms.md).

#include <Eigen/Core>
#include <vector>

#include "msk/model/model.hpp"
#include "msk/path/moment_arm.hpp"

namespace msk {

/// Adds OpenSim's omission to `arms` (paths x coordinates, −dL/dq as CalcMomentArms returns it
/// at q) for every path with a moving point. Uses ws (re-evaluates those paths at q).
void AddOpenSimMovingPointOmission(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> arms);

}  // namespace msk
