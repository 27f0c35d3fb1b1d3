#pragma once
/// @file
/// Inverse dynamics over a motion (docs/requirements.md §5): the frame loop every tool that
/// needs generalized forces runs — msk-id, the coupled trial — written once.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "msk/core/frame_range.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/external_loads.hpp"
#include "msk/id/inverse_dynamics.hpp"

namespace msk {

struct InverseDynamicsRunOptions {
  /// Sample the loads at each frame's time clamped to their data's span (a trial's motion
  /// may start or end a sample beyond the sensor's); else at the frame's time as it is.
  bool hold_loads_at_ends = false;
  /// Called after each frame with the number of frames done (progress display).
  std::function<void(int)> progress;
};

/// τ (one row per entry of `frames`, indices into the smoothed coordinates; FrameIndices makes
/// them from a range) with the external loads (none when `loads` is empty) placed at each
/// frame's body poses. `id` keeps its options (coordinate limit forces, excluded forces).
Eigen::MatrixXd RunInverseDynamics(InverseDynamics& id, const SmoothedCoordinates& coordinates, const ExternalLoadSet& loads,
                                   const std::vector<int>& frames, const InverseDynamicsRunOptions& options = {});

}  // namespace msk
