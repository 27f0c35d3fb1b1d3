#pragma once
/// @file
/// Marker IK for a first frame, when the only guess is the model's default pose. A participant
/// standing far from it (turned, displaced, arms raised) can pull a solve from there into a
/// minimum with limbs at their limits, where OpenSim's assembler, from the same pose, finds a
/// better one. So several starts are solved to convergence and the lowest weighted cost kept:
/// the default pose itself; the joints on ground first with the rest held; every coordinate
/// unclamped first; each joint alone outward from ground first. Measured on Rajagopal's walking
/// trial, frame 0: weighted cost 0.1451 m² from the default pose alone, 0.1401 m² kept here
/// (OpenSim 0.1409 m²); the first start alone left the left arm at its rotation limit.

#include <Eigen/Core>
#include <vector>

#include "msk/ik/marker_ik.hpp"

namespace msk {

/// Solves the frame from q's value (normally the default pose) by the starts above; q holds the
/// best solution on return (couplers applied), and its result is returned.
IkFrameResult SolveFirstFrame(const Model& model, const std::vector<IkMarkerTask>& markers, const std::vector<IkCoordinateTask>& coordinates,
                              const IkOptions& options, const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q);

}  // namespace msk
