#pragma once
/// @file
/// Marker-based inverse kinematics (docs/requirements.md §4), frame by frame:
///   min_q  Σ_i w_i ‖x_i^exp − x_i(q)‖² + Σ_c w_c (q_c − q_c^goal)²
/// over the free coordinates (independent of the couplers and not locked), with the dependent
/// coordinates following their couplers and clamped coordinates kept in range. Solved by
/// projected Levenberg–Marquardt (Moré 1978, "The Levenberg-Marquardt algorithm:
/// implementation and theory") from the previous frame's solution, the Jacobian analytic
/// (model/motion_jacobian.hpp: one pass over the joints instead of 2n forward kinematics). A
/// small absolute damping keeps steps finite at kinematic singularities (MoBL-ARMS's thorax
/// sits at a gimbal lock).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/core/status.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"
#include "msk/model/motion_jacobian.hpp"

namespace msk {

struct IkMarkerTask {
  int marker = -1;  ///< index into Model::markers
  double weight = 1;
};

struct IkCoordinateTask {
  int coordinate = -1;
  double weight = 1;
  double value = 0;  ///< rad or m
};

struct IkOptions {
  int max_iterations = 100;
  double step_tolerance = 1e-9;  ///< stop when no free coordinate moves by more (rad or m); linear convergence at ~0.25 per step leaves q within ~3e-10 of the optimum
  double cost_tolerance = 1e-16;  ///< ... or the weighted cost falls below this (m²)
  std::vector<int> locked;        ///< extra coordinates held at their given value
  /// Keep the model's clamped coordinates in their ranges (false: every coordinate free of its
  /// range, one of SolveIkFromStarts' starts; an option rather than a copy of the model).
  bool clamp = true;
};

struct IkFrameResult {
  Status status = Status::kOk;
  int iterations = 0;
  int markers_used = 0;
  double total_squared_error = 0;  ///< Σ ‖x^exp − x(q)‖² over the markers used, m² (unweighted)
  double cost = 0;                 ///< the weighted objective at the solution (markers and coordinate tasks)
  double rms_error = 0, max_error = 0;  ///< m
  int worst_marker = -1;  ///< index into Model::markers, −1 when no marker was used
};

/// An IK problem, fixed once built: the model, the tasks, the options and the coordinates it
/// moves. Nothing in it changes while solving, so threads share one, each with its own
/// IkWorkspace (libphri's RobotModel / RobotWorkspace split). The model must outlive it.
class IkProblem {
 public:
  /// Throws std::invalid_argument for a task naming a marker or coordinate the model lacks.
  IkProblem(const Model& model, std::vector<IkMarkerTask> markers, std::vector<IkCoordinateTask> coordinates = {}, IkOptions options = {});

  const Model& model() const { return *model_; }
  const std::vector<IkMarkerTask>& marker_tasks() const { return markers_; }
  /// The coordinate tasks; their `value`s are where each frame starts (IkWorkspace::coordinate_values).
  const std::vector<IkCoordinateTask>& coordinate_tasks() const { return coords_; }
  const IkOptions& options() const { return options_; }
  /// The coordinates IK moves: independent of the couplers and not locked.
  const std::vector<int>& free_coordinates() const { return free_; }
  /// Rows of the weighted residual: three per marker task, one per coordinate task.
  Eigen::Index num_residuals() const { return 3 * static_cast<Eigen::Index>(markers_.size()) + static_cast<Eigen::Index>(coords_.size()); }

 private:
  const Model* model_;
  std::vector<IkMarkerTask> markers_;
  std::vector<IkCoordinateTask> coords_;
  IkOptions options_;
  std::vector<int> free_;
};

/// Everything a solve of one IkProblem writes, sized once for it: a warm solve allocates
/// nothing. One per thread.
struct IkWorkspace {
  explicit IkWorkspace(const IkProblem& problem);
  const IkProblem* problem;  ///< the problem it was sized for (SolveIk refuses others, as CalcBodyPoses refuses another model's workspace)
  /// The values the coordinate tasks pull towards, in the problem's task order (rad or m): the
  /// problem's own until a caller sets a frame's (a reference that changes frame by frame).
  std::vector<double> coordinate_values;
  KinematicsWorkspace kinematics;
  MotionJacobianWorkspace jacobians;
  Eigen::Matrix3Xd point_jacobian;
  Eigen::Matrix3Xd markers;  ///< the model's markers in ground at the last residual
  std::vector<int> used;     ///< marker tasks present this frame
  Eigen::VectorXd r, r_trial, q_trial, q_step, g, delta;
  Eigen::MatrixXd J, A, JtJ;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;  ///< sized once: a factorisation per damping try would allocate
};

/// One frame. targets: 3 x num_markers of the model, in ground, m (NaN columns: missing this
/// frame). q: size nq, the previous solution on entry (warm start), the solution on return,
/// with the couplers applied. Throws std::invalid_argument for inputs of the wrong size or a
/// workspace made for another problem.
IkFrameResult SolveIk(const IkProblem& problem, IkWorkspace& ws, const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q);
/// A frame with no previous solution, q holding only a guess (the default pose): solved from
/// several starts and the lowest cost kept (ik/marker_ik_starts.cpp). Allocates.
IkFrameResult SolveIkFromStarts(const IkProblem& problem, IkWorkspace& ws, const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                                Eigen::Ref<Eigen::VectorXd> q);

/// A problem with its workspace, for code that solves on one thread (the tools, the pipeline).
class MarkerIk {
 public:
  MarkerIk(const Model& model, std::vector<IkMarkerTask> markers, std::vector<IkCoordinateTask> coordinates = {}, IkOptions options = {})
      : problem_(model, std::move(markers), std::move(coordinates), std::move(options)), ws_(problem_) {}
  MarkerIk(const MarkerIk&) = delete;  // the workspace is the problem's
  MarkerIk& operator=(const MarkerIk&) = delete;

  IkFrameResult Solve(const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q) { return SolveIk(problem_, ws_, targets, q); }
  IkFrameResult SolveFromStarts(const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q) {
    return SolveIkFromStarts(problem_, ws_, targets, q);
  }
  const std::vector<int>& free_coordinates() const { return problem_.free_coordinates(); }
  /// The value coordinate task k (in the constructor's order) pulls towards from the next
  /// Solve on (rad or m): a reference that changes frame by frame (from_file tasks).
  void SetCoordinateValue(size_t k, double value) { ws_.coordinate_values.at(k) = value; }
  const IkProblem& problem() const { return problem_; }

 private:
  IkProblem problem_;
  IkWorkspace ws_;
};

}  // namespace msk
