#pragma once
/// @file
/// Static optimisation over a motion (docs/requirements.md §6): the frame loop msk-so, the
/// coupled trial and its simulator run, written once. Frames are solved in order, each warm
/// started from the last; a frame that cannot be solved is reported in its status row (and to
/// the callback), never hidden.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "msk/core/table.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/external_loads.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/so/held_activations.hpp"
#include "msk/so/static_optimization.hpp"

namespace msk {

struct SoTrajectory {
  Eigen::VectorXd time;        ///< of each solved frame
  Eigen::MatrixXd activation;  ///< frames × actuators (StaticOptimizer::actuator_names())
  Eigen::MatrixXd force;       ///< frames × actuators
  Eigen::MatrixXd status;      ///< frames × SoStatusLabels()
  int failed = 0;              ///< frames not solved
};

/// converged (1/0), iterations, constraint_residual (N m), reserve_max, constrained_coordinates,
/// ipopt (1 if Ipopt solved it).
const std::vector<std::string>& SoStatusLabels();

struct SoRunOptions {
  const HeldActivations* held = nullptr;  ///< activations held (the grip override); none if null
  /// After each frame: its position in `frames`, its frame index and the result.
  std::function<void(int, int, const SoFrameResult&)> on_frame;
};

/// Solves the frames `frames` (indices into the smoothed coordinates) with the generalized
/// forces `tau` (one row per entry of `frames`).
SoTrajectory RunStaticOptimization(StaticOptimizer& so, const SmoothedCoordinates& coordinates, const Eigen::Ref<const Eigen::MatrixXd>& tau,
                                   const std::vector<int>& frames, const SoRunOptions& options = {});

/// Inverse dynamics, then static optimisation, over `frames` of a smoothed motion with its loads:
/// what msk-so runs once its inputs are read, and Python's msk.static_optimization. `held`, if
/// given, holds activations by actuator name (HeldActivations; `held_name` names it in errors).
/// `actuators`, if given, receives the columns of the result (StaticOptimizer::actuator_names).
SoTrajectory RunMotionStaticOptimization(const Model& model, const SmoothedCoordinates& motion, const ExternalLoadSet& loads,
                                         const std::vector<int>& frames, const StaticOptimizationOptions& options,
                                         const InverseDynamicsOptions& id_options, const Table* held, const std::string& held_name,
                                         const std::function<void(int, int, const SoFrameResult&)>& on_frame = {},
                                         std::vector<std::string>* actuators = nullptr);

}  // namespace msk
