#pragma once
/// @file
/// Marker inverse kinematics over a motion (docs/requirements.md §4): the frame loop msk-ik, the
/// coupled trial and its simulator run, written once. Each frame starts from the previous
/// frame's solution; a frame that does not converge is reported in its row, never hidden.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "msk/ik/marker_ik.hpp"

namespace msk {

struct IkTrajectory {
  Eigen::MatrixXd q;       ///< coordinates × frames
  Eigen::MatrixXd errors;  ///< frames × IkErrorLabels()
  int failed = 0;          ///< frames whose status is not ok
  double worst_rms = 0, worst_max = 0;  ///< m, over the frames
};

/// total_squared_error (m²), marker_error_RMS (m), marker_error_max (m), worst_marker (index),
/// iterations, status (0 ok, 1 iteration limit, 4 no markers): the columns of OpenSim's
/// _ik_marker_errors.sto and the solver's report.
const std::vector<std::string>& IkErrorLabels();

struct IkRunOptions {
  /// The first frame from q_start as a guess only (MarkerIk::SolveFromStarts), as when it is the
  /// model's default pose; the later frames start from the one before either way.
  bool search_first_frame = false;
  /// After each frame: its index and the result (progress, a check on the fit).
  std::function<void(int, const IkFrameResult&, const Eigen::VectorXd&)> on_frame;
};

/// Solves `frames` frames from `q_start`. `targets_of(f, targets)` fills frame f's experimental
/// marker positions (3 × the model's markers, in ground, m; NaN columns are missing); `targets`
/// keeps its content between frames.
IkTrajectory RunMarkerIk(MarkerIk& ik, int frames, const Eigen::VectorXd& q_start, int num_markers,
                         const std::function<void(int, Eigen::Matrix3Xd&)>& targets_of, const IkRunOptions& options = {});

}  // namespace msk
