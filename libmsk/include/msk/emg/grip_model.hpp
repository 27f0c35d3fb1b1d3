#pragma once
/// @file
/// The grip-strength model (docs/requirements.md §7, thesis §5.3.5, §5.4.2): range-normalised grip force as a
/// function of range-normalised FDP activation, after the two-element EMG–force relation of
/// Woods & Bigland-Ritchie (1983, Am J Phys Med 62(6)): slow (type I) fibres add force until they
/// saturate at 30 % MVC, after which only the fast fibres add, so force rises along one line up
/// to the knee and along another beyond it:
///   F(E) = F_k + s_low  (E − E_k)   for E ≤ E_k,
///   F(E) = F_k + s_high (E − E_k)   for E > E_k,       F_k = 0.3.
/// Fitted by least squares on isometric trials (33/66/100 % MVC), validated by RMSE on exercise
/// trials, participants with an error more than 3 standard deviations above the others' mean
/// left out, and inverted to turn a measured grip force into an FDP/EDC activation.

#include <string>
#include <vector>

namespace msk {

struct GripModel {
  double knee_force = 0.3;  ///< F_k, normalised force where the slow fibres saturate
  double knee_activation = 0.5;  ///< E_k
  double slope_low = 1, slope_high = 1;  ///< s_low, s_high (force per activation)

  double Force(double activation) const;
  /// The inverse (both slopes positive): the activation that produces `force`, clamped to [0, 1].
  double Activation(double force) const;
};

struct GripSample {
  int participant = 0;
  double activation = 0;  ///< normalised FDP intensity
  double force = 0;       ///< normalised grip force
};

struct ParticipantError {
  int participant = 0;
  int samples = 0;
  double rmse = 0;
  double force_rms = 0;  ///< RMS of the group's forces, the scale of its relative error
};

struct GripFit {
  GripModel model;
  double rmse = 0;  ///< over the samples used
  std::vector<ParticipantError> participants;  ///< every participant, on the final model
  std::vector<int> outliers;                   ///< participants left out of the fit
  double mean_rmse = 0, sd_rmse = 0;           ///< over the kept participants
};

struct GripFitOptions {
  double knee_force = 0.3;
  double outlier_sd = 3;  ///< a participant is left out when RMSE > mean + outlier_sd · sd of the others
  bool remove_outliers = true;
  /// Apply the rule to log RMSE: within one participant the RMSE of a trial grows with its level
  /// (the RMS windows scatter in proportion to the signal, times the slope), so trial errors
  /// spread multiplicatively. On 40 simulated sessions (tests/trial/grip_session) the clean
  /// trials reached z = 3.4 on RMSE but 2.4 on log RMSE, the planted outliers at least 4.0.
  bool log_errors = false;
};

/// Least squares over (E_k, s_low, s_high): for a fixed knee the model is linear in the slopes,
/// so the knee is found by a profile search (a fine grid over the observed activations, then a
/// golden-section refinement) with the slopes solved in closed form at each knee. Outliers (thesis
/// §5.4.2): a participant — or any group: msk-emg session groups by trial — whose RMSE on the model
/// fitted without the outliers exceeds the other non-outliers' mean by outlier_sd standard
/// deviations. Two outliers pull the fit and each other's yardstick, so the search starts from
/// the groups far from a robust fit (Tukey-biweight IRLS) and then applies the rule to every
/// group until the outlier set repeats. Throws std::invalid_argument with too few samples
/// or no spread in activation.
GripFit FitGripModel(const std::vector<GripSample>& samples, const GripFitOptions& options = {});

/// RMSE of the model per participant (e.g. on the exercise trials for validation).
std::vector<ParticipantError> GripErrors(const GripModel& model, const std::vector<GripSample>& samples);

}  // namespace msk
