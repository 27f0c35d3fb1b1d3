#pragma once
// Training the intent model of a study (thesis §4.4): pHRIP over coupled trials, each trial's
// robot log (robot_joints.sto + wrench.sto, via its manifest) one demonstration, with the two
// observation variances optionally chosen by k-fold cross-validation over the demonstrations.
// phri-mp train's, and Python's msk.train_intent_model.

#include <string>
#include <vector>

#include "phri/io/phrip_model_file.hpp"
#include "phri/mp/phrip.hpp"
#include "trial/interaction.hpp"

namespace trial {

struct IntentTrainingOptions {
  int basis = 20;                    ///< DMP basis functions per DoF
  int force_samples = 100;           ///< z: samples per force DoF in θ
  double ridge = 1e-6;               ///< added to Σ_θ's diagonal
  double force_variance = 1;         ///< σ² of the forces, N² (replaced by cross-validation when cv_folds > 0)
  double trajectory_variance = 1e-6;  ///< σ² of the positions, m² (likewise)
  int cv_folds = 3;                  ///< 0: keep the variances given
  double cv_fraction = 0.3;          ///< observed fraction the cross-validation scores
  IntentSpace space;                 ///< the grip point in 3-D (default), planar, or the robot's joints
};

/// The model file (demonstrations, options, phase reference, variances) from at least two trial
/// manifests. Throws std::invalid_argument for too few trials or demonstrations for the folds,
/// and what the readers and phri::Phrip throw for bad trials.
phri::PhripModelFile TrainIntentModel(const std::vector<std::string>& manifests, const IntentTrainingOptions& options);

/// "force" (pHRIP), "trajectory" (IP) or "force-trajectory" (both); std::invalid_argument otherwise.
phri::PhripObservation ParseIntentMethod(const std::string& method);

}  // namespace trial
