#pragma once
/// @file
/// A cohort's grip calibrations pooled as the thesis pools its ten participants (§5.4): one
/// grip model over every participant's range-normalised isometric pairs with outlier
/// participants left out (RMSE beyond the others' mean by 3 SD, §5.4.2), its per-participant
/// RMSE on the exercise trials (the thesis: μ = 0.2035, σ = 0.1207), the FDP-vs-EDC ANOVA and
/// Table 5.4 on every participant's trial peaks, and the fatigue ANOVA of §5.5.1 on every
/// participant's first and last two 100 % trials (F(1, 38) for ten participants).

#include <string>
#include <vector>

#include "msk/emg/grip_calibration.hpp"

namespace msk {

struct GripCohort {
  std::vector<std::string> participants;
  GripFit fit;  ///< ParticipantError::participant indexes `participants`
  std::vector<ParticipantError> validation;  ///< per participant, exercise trials, on the cohort model
  double validation_rmse = 0, validation_sd = 0;
  GripPeakStatistics peaks;
  GripFatigueTest fatigue;
  int fatigue_first = 0, fatigue_last = 0;  ///< trials in each group
};

/// Throws std::invalid_argument when no member has isometric pairs.
GripCohort PoolGripCalibrations(const std::vector<GripCalibration>& members, const GripFitOptions& options = {});

}  // namespace msk
