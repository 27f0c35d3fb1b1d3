#pragma once
/// @file
/// The FDP/EDC activation of a trial (thesis §5.3.6), from the participant's calibration
/// session: either the trial's own FDP sEMG intensity normalised with the session's range (the
/// thesis' choice) or the measured grip force, normalised with the session's force range,
/// through the participant's fitted grip model.

#include <Eigen/Core>

#include "msk/emg/grip_calibration.hpp"
#include "msk/emg/grip_model.hpp"
#include "msk/emg/normalisation.hpp"

namespace msk {

/// Per sample of `x` (raw sEMG at fs): the RMS over the `options.rms_window` centred on the
/// sample (the calibration's intensity measure, its DC offset removed first; the window
/// shrinks to what exists at the ends), its square low-passed at `cutoff_hz` (2nd-order
/// zero-phase Butterworth; ≤ 0: none), range-normalised and clamped to [0, 1].
Eigen::VectorXd GripActivationFromEmg(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const IntensityRange& fdp,
                                      const GripCalibrationOptions& options, double cutoff_hz = 1.0);

/// Per sample of `force` (N): the grip model's inverse at the range-normalised force.
Eigen::VectorXd GripActivationFromForce(const Eigen::Ref<const Eigen::VectorXd>& force, const IntensityRange& range, const GripModel& model);

}  // namespace msk
