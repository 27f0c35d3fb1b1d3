#pragma once
// The intent step of a coupled trial: a trained pHRIP model (phri/io/phrip_model_file.hpp)
// sees the first part of the trial's movement and generates the rest (thesis §4.4); scored
// like the intent evaluation (phri/mp/intent_evaluation.hpp): only the generated continuation,
// against the trial's own (or its truth, where the manifest gives one), both resampled to 50
// points. The model's labels say its space (trial/interaction.hpp): the grip point in 3-D or
// in the plane, or the robot's joints (pHRIP-q), whose trajectories are scored through the
// robot's forward kinematics.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "msk/core/table.hpp"
#include "phri/io/phrip_model_file.hpp"
#include "trial/interaction.hpp"

namespace trial {

struct TrialIntent {
  int observed = 0;            ///< samples of the movement given to the model
  double phase = 0;            ///< the estimated phase of the last observed sample
  int from = 0;                ///< first generated sample of the continuation
  std::vector<std::string> labels;  ///< the model's position labels (x, y[, z] or joint names)
  Eigen::MatrixXd trajectory;  ///< the generated trajectory (robot clock), in the model's positions
  /// The grip point of `trajectory` in the robot's world (x, y[, z]: the model's force DoF):
  /// `trajectory` itself for a grip-point model, its forward kinematics for a joint-space one.
  Eigen::MatrixXd path;
  bool scored = false;         ///< false when the whole file was the observation (nothing left to compare)
  double rmse = 0;             ///< m, the continuation's grip point against the trial's own
  double dtw = 0;              ///< m, their DTW distance
  double endpoint_error = 0;   ///< m, generated end against the trial's end
  double prior_rmse = 0;       ///< m, the same score for the prior mean (nothing observed conditions it)
  double prior_dtw = 0;
  /// With samples > 0: that many trajectories drawn from p(θ | observation), their grip points'
  /// mean and central 95 % band per sample (phri::BandOf), the size of `path`.
  int samples = 0;
  Eigen::MatrixXd sample_mean, lower, upper;
};

/// The phase reference a model aligns an observation to (eq 4.7): the file's, or for a
/// joint-space model (pHRIP-q) the demonstrations' mean grip path through `trial`'s robot and
/// handle — the observed grip point is aligned, not the joint angles, which would weigh the
/// joints that separate the targets as much as those that carry the reach.
Eigen::MatrixXd IntentPhaseReference(const phri::PhripModelFile& file, const TrialInteraction& trial);

/// `what`: force only (pHRIP), trajectory only (IP) or both; fraction of the movement observed,
/// in (0, 1]. 1: the trial is itself a partial observation, all of it observed and nothing scored.
/// `model` is built once from `file` (phri::Phrip(file.demonstrations, file.options)) and reused.
/// `phase_reference`: IntentPhaseReference(file, trial), when the caller infers the same trial
/// more than once (else it is made here). Throws std::invalid_argument when the model's space
/// does not fit the trial (a joint-space model of another robot).
TrialIntent InferTrialIntent(const phri::Phrip& model, const phri::PhripModelFile& file, const TrialInteraction& trial, double fraction,
                             phri::PhripObservation what, int samples = 0, std::uint64_t seed = 1, const Eigen::MatrixXd* phase_reference = nullptr);

/// The intent as a table on the robot's clock from `start_time` (intent.sto): a joint-space
/// model's joint angles, then the grip point x, y[, z] of the inferred (posterior mean)
/// trajectory, and with samples the samples' mean and 95 % band (x_mean, y_mean, …, x_lower,
/// …, x_upper, …).
msk::Table TrialIntentTable(const TrialIntent& intent, double start_time, double rate, int movement_samples);

}  // namespace trial
