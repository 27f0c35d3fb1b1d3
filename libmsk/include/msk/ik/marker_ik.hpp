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

class MarkerIk {
 public:
  MarkerIk(const Model& model, std::vector<IkMarkerTask> markers, std::vector<IkCoordinateTask> coordinates = {},
           IkOptions options = {});

  /// targets: 3 x num_markers of the model, in ground, m (NaN columns: missing this frame).
  /// q: size nq, the previous solution on entry (warm start), the solution on return, with
  /// the couplers applied.
  IkFrameResult Solve(const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q);
  /// Solve for a frame with no previous solution, q holding only a guess (the default pose):
  /// solved from several starts and the lowest cost kept (ik/marker_ik_starts.cpp). Allocates.
  IkFrameResult SolveFromStarts(const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q);

  const std::vector<int>& free_coordinates() const { return free_; }
  /// The value coordinate task k (in the constructor's order) pulls towards from the next
  /// Solve on (rad or m): a reference that changes frame by frame (from_file tasks).
  void SetCoordinateValue(size_t k, double value) { coords_.at(k).value = value; }

 private:
  double Residual(const Eigen::VectorXd& q, const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::VectorXd& r);
  const Model& model_;
  std::vector<IkMarkerTask> markers_;
  std::vector<IkCoordinateTask> coords_;
  IkOptions options_;
  std::vector<int> free_;
  KinematicsWorkspace ws_;
  MotionJacobianWorkspace jac_;
  Eigen::Matrix3Xd point_jacobian_;
  Eigen::Matrix3Xd p_;
  std::vector<int> used_;  // marker tasks present this frame
  // Scratch, sized once.
  Eigen::VectorXd r_, r_trial_, q_trial_, q_step_, g_, delta_;
  Eigen::MatrixXd J_, A_, JtJ_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;  ///< sized once: a factorisation per damping try would allocate
};

}  // namespace msk
