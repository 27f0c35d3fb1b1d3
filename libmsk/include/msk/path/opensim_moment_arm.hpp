#pragma once
/// @file
/// The moment arm OpenSim 4.6 actually applies, for reproducing its numbers.
///
/// OpenSim turns a path tension into generalized forces segment by segment
/// (GeometryPath::addInEquivalentForces): a pair of point forces along each straight segment
/// whose ends lie on different bodies, at the points where the path touches them (wrap tangent
/// points included, held in the wrap's body), along the direction between the two as it reads
/// them in ground (a tangent point's stale first-read location, path/geometry_path.cpp), plus,
/// for a MovingPathPoint, the work of its motion relative to its body. That is the rate of
/// change of the length with every contact frozen in its body (and the directions held). Its `computeMomentArm` and the torques its StaticOptimization balances are this,
/// not −dL/dq; the two differ wherever moving the contacts changes the length to first order:
/// moving points on same-body segments (whose terms it skips), and wrap placements that are not
/// the shortest path — its ellipsoid plane through the "hybrid" point c1, its torus tube at the
/// point its search stops, its cylinder tangent points slid only to 0.1° (docs/moment_arms.md).

#include <Eigen/Core>
#include <vector>

#include "msk/model/model.hpp"
#include "msk/path/moment_arm.hpp"

namespace msk {

/// OpenSim's applied moment arms (paths × coordinates) at q: central differences (step h) of the
/// work of unit forces along the different-body straight segments, the contacts found at q
/// frozen in their bodies (moving points following their functions) and the directions held.
/// With PathConvention::kOpenSim the directions are the ones OpenSim reads. `speed_arms`, if
/// given, gets the same rate over every straight segment, same-body ones included: OpenSim's
/// lengthening speed (GeometryPath::getLengtheningSpeed, which its muscles' fibre velocity and so
/// its StaticOptimization's optimal forces follow) is −speed_arms·u. Uses ws.
void CalcOpenSimAppliedMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> arms, double h = 1e-6,
                                  Eigen::MatrixXd* speed_arms = nullptr);

}  // namespace msk
