#pragma once
/// @file
/// Choosing a low-pass cutoff from the data alone: Winter's residual analysis (Winter,
/// Biomechanics and Motor Control of Human Movement, 4th ed. 2009, §3.4.4.3). The residual
/// R(f) = RMS(x − x̂_f) of the signal against its low-passed copy falls steeply while the
/// filter still removes signal and then, where only (white) noise is left above f, linearly to
/// zero at the Nyquist frequency. The straight line fitted to that noise-only part,
/// extrapolated to f = 0, gives the noise's RMS a; the cutoff is the lowest f whose residual
/// has come down to a: below it the filter removes more than noise, above it lets noise through.

#include <Eigen/Core>

namespace msk {

struct ResidualCutoffOptions {
  double f_min = 0.5;          ///< Hz: lowest cutoff considered
  double f_step = 0.25;        ///< Hz: the grid
  double noise_from = 0.125;   ///< fractions of the sampling rate: the band where the residual
  double noise_to = 0.25;      ///< is taken to be noise only (15.6–31.3 Hz at 125 Hz)
};

struct ResidualCutoff {
  double cutoff_hz = 0;
  double noise_rms = 0;  ///< a, in the signal's units
};

/// The cutoff of OpenSim's zero-lag 3rd-order Butterworth (SmoothCoordinates' filter, with its
/// odd-reflection padding) for samples x at interval dt (s). A signal that stays below the noise
/// line at every cutoff (a constant, or noise only) gets f_min.
ResidualCutoff ChooseCutoffByResidual(const Eigen::Ref<const Eigen::VectorXd>& x, double dt, const ResidualCutoffOptions& options = {});

}  // namespace msk
