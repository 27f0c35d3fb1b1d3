#pragma once
/// @file
/// One marker frame in, one frame of q, q̇, q̈, τ and activations out: IK → derivatives → ID →
/// static optimisation, for streaming (a live trial) where the offline tools need the whole
/// motion first. Each stage is the library's own (MarkerIk, InverseDynamics, StaticOptimizer),
/// warm-started from the previous frame, and a warm frame allocates nothing.
///
/// Derivatives: q̇ and q̈ of the frame `lag` frames back, from the least-squares quadratic
/// through the 2·lag + 1 newest IK solutions (a Savitzky–Golay filter, uniform frame period T):
///   q̇ = Σ_k k q_k / (T Σ_k k²),   q̈ = 2 c / T²,  c = (n Σ_k k² q_k − S₂ Σ_k q_k) / (n S₄ − S₂²),
/// k = −lag…lag, n = 2·lag + 1, S₂ = Σ k², S₄ = Σ k⁴. The outputs are therefore `lag` frames
/// late (20 ms at 100 Hz with the default lag 2); the first 2·lag frames produce none.

#include <Eigen/Core>
#include <vector>

#include "msk/id/inverse_dynamics.hpp"
#include "msk/ik/marker_ik.hpp"
#include "msk/so/static_optimization.hpp"

namespace msk {

struct FramePipelineOptions {
  double frame_period = 0.01;  ///< s between marker frames
  int lag = 2;                 ///< frames of delay of the derivative window (≥ 1)
  IkOptions ik;
  InverseDynamicsOptions id;
  StaticOptimizationOptions so;
};

/// What the pipeline produced for one frame: `ready` once the window is full; then the frame
/// `lag` frames back, its IK status (of that frame's solve) and SO result.
struct FrameOutput {
  bool ready = false;
  double time = 0;               ///< of the frame the outputs describe
  IkFrameResult ik;              ///< of the frame the outputs describe
  Eigen::VectorXd q, qdot, qddot, tau;  ///< size nq
  SoFrameResult so;              ///< activations and forces per actuator (StaticOptimizer order)
};

class FramePipeline {
 public:
  /// `markers`: the IK tasks (model marker indices and weights). Throws std::invalid_argument
  /// for a non-positive frame period, a lag below 1, or what the stages refuse.
  FramePipeline(const Model& model, std::vector<IkMarkerTask> markers, FramePipelineOptions options = {});

  /// Starts a new trial from q0 (size nq): clears the derivative window.
  void Reset(const Eigen::Ref<const Eigen::VectorXd>& q0);

  /// One frame at `time`: marker positions (3 x model markers, NaN columns missing), the loads
  /// on the model at the frame `lag` frames back (ground frame), and the activations to hold
  /// then (size num_actuators with NaN for free ones, or empty). Returns the outputs, which
  /// stay valid until the next call.
  const FrameOutput& Step(double time, const Eigen::Ref<const Eigen::Matrix3Xd>& markers, const std::vector<AppliedLoad>& loads,
                          const Eigen::VectorXd& held);

  const StaticOptimizer& static_optimizer() const { return so_; }
  const std::vector<std::string>& actuator_names() const { return so_.actuator_names(); }

 private:
  const Model& model_;
  FramePipelineOptions options_;
  MarkerIk ik_;
  InverseDynamics id_;
  StaticOptimizer so_;
  // The derivative window: the newest 2·lag + 1 IK solutions, times and statuses, as a ring.
  std::vector<Eigen::VectorXd> window_q_;
  std::vector<double> window_t_;
  std::vector<IkFrameResult> window_ik_;
  Eigen::VectorXd q_;  ///< the IK warm start: the last solution
  Eigen::VectorXd sum_q_, sum_kq_, sum_k2q_;
  double S2_ = 0, S4_ = 0;  ///< Σ k², Σ k⁴ over the window (module comment)
  int filled_ = 0, newest_ = -1;
  FrameOutput out_;
};

}  // namespace msk
