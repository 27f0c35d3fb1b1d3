#pragma once
/// @file
/// One participant's grip calibration session analysed as thesis chapter 5 does it: every
/// trial's sEMG rectified, enveloped and cut into RMS windows (§5.3.4), FDP and EDC
/// range-normalised over the session (the quietest window of the relaxed hold to the loudest
/// window of any trial) and the grip force likewise, normalised FDP paired with grip force
/// window by window, the two-element grip model fitted on the isometric trials with outlier
/// trials left out (§5.3.5, §5.4.2), validated on the exercise trials, the FDP-vs-EDC ANOVA and
/// the correlation table on the trials' peaks (§5.4.1, Table 5.4), and the fatigue analysis of
/// §5.5.1 (peak frequency of each 100 % trial's first third, FFT and smoothed Welch PSD, first
/// against last two 100 % trials). A trial that cannot be used — its file missing, a flat-line
/// channel, a grip that never reached the instructed level — is reported with the reason and
/// left out; the rest of the session is analysed. In memory: msk/io/grip_session_file.hpp reads
/// and writes the files.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/core/table.hpp"
#include "msk/emg/envelope.hpp"
#include "msk/emg/grip_model.hpp"
#include "msk/emg/normalisation.hpp"
#include "msk/emg/spectrum.hpp"
#include "msk/emg/statistics.hpp"

namespace msk {

enum class GripTrialKind { kIsometric, kExercise };

/// One trial of the session as recorded: raw sEMG (a column per channel, uniform sampling) and
/// the dynamometer's grip force (N), the instructed level and the visual cue.
struct GripTrial {
  std::string name;
  GripTrialKind kind = GripTrialKind::kIsometric;
  double level = 1;   ///< instructed grip, fraction of MVC (0.33, 0.66, 1)
  double cue = 3;     ///< s into the recording when the participant is told to squeeze
  double hold = 5;    ///< s the squeeze is held from the cue
  Table emg, grip;    ///< empty when `problem` says why they could not be read
  std::string emg_file, grip_file;  ///< for messages
  std::string problem;  ///< set by the reader when the trial's data could not be read
};

struct GripSession {
  std::string participant;
  std::string file;  ///< the manifest, for messages
  std::string fdp_channel = "FDP", edc_channel = "EDC";
  double rest_from = 0.5, rest_to = 3.0;  ///< s: the relaxed hold whose quietest window is the minimum
  std::vector<GripTrial> trials;  ///< in the order they were recorded
};

/// The grip fit over one session's trials: the thesis' rule on log RMSE (see GripFitOptions).
inline GripFitOptions TrialFitOptions() {
  GripFitOptions o;
  o.log_errors = true;
  return o;
}

/// What the top of a range is (§5.3.4 takes "the maximum RMS value across all trials").
enum class RangeTop {
  /// The loudest 0.25 s window of any trial, as the thesis does. An extreme value: the windows
  /// scatter by ~10 % (tests/trial/grip_session), so on simulated sessions the loudest lies
  /// ~20 % above the RMS of the full drive and every normalised activation comes out ~0.8 × the
  /// truth.
  kLoudestWindow,
  /// The strongest trial's plateau: the largest over the trials of the median window in the
  /// hold's plateau (from `plateau_delay` after the cue to the end of the hold). The same
  /// "maximum over the session" without the extreme-value bias. Default.
  kStrongestHold,
};

struct GripCalibrationOptions {
  RangeTop range_top = RangeTop::kStrongestHold;
  double plateau_delay = 1.5;      ///< s after the cue: the reaction and the ramp are over (§5.5.1 saw a ramp)
  EnvelopeSettings envelope;       ///< 4th order, 4 Hz (§5.3.4)
  double trim = 0.5;               ///< s dropped at both ends of the envelope (§5.3.4)
  double rms_window = 0.25, rms_hop = 0.05;  ///< s (§5.3.4)
  GripFitOptions fit = TrialFitOptions();  ///< knee at 30 % force, outlier trials beyond 3 SD of log RMSE
  /// A trial whose peak grip force stays under this fraction of its instructed level (of the
  /// session's largest force) did not do what was asked and is left out.
  double weak_fraction = 0.5;
  /// A channel is flat when its raw signal's standard deviation over the trial is below this
  /// fraction of the median over the session's trials (an electrode off the skin).
  double flat_fraction = 0.05;
  /// §5.5.1: the part analysed starts this long after the cue, runs to the end of the
  /// recording, and is split in `fatigue_parts`; the first is used.
  double fatigue_offset = 0.5;
  int fatigue_parts = 3;
  WelchSettings welch;             ///< 256-sample segments, half overlap
  int smooth_window = 40;          ///< bins of the Gaussian smoothing of the Welch PSD (§5.5.1)
  int fatigue_trials = 2;          ///< first and last this many 100 % trials
};

/// One trial's outcome.
struct GripTrialResult {
  std::string name;
  GripTrialKind kind = GripTrialKind::kIsometric;
  double level = 1;
  bool used = false;      ///< in the normalisation and the fit or validation
  std::string problem;    ///< why not (empty when used)
  bool outlier = false;   ///< isometric trial left out of the fit by the 3 SD rule
  double rmse = 0;        ///< of its samples on the final model (NaN when not used)
  double peak_fdp = 0, peak_edc = 0, peak_force = 0;  ///< normalised maxima in the hold
  double peak_force_newton = 0;
  int samples = 0;        ///< window pairs
  /// §5.5.1 features of the first part, per channel (FDP, EDC); NaN when not computed.
  double fft_peak_hz[2] = {0, 0}, welch_peak_hz[2] = {0, 0};
};

/// A PSD of one part of a 100 % trial (the Fig 5.13 panels).
struct GripPartSpectrum {
  int trial = 0;  ///< index into GripCalibration::trials
  int part = 0;   ///< 0-based
  Eigen::VectorXd frequency, fdp, edc;  ///< Welch PSD, Gaussian-smoothed
};

/// §5.4.1 on trials' peaks: FDP against EDC on the 100 % isometric trials, and Table 5.4's
/// correlations (order EDC, FDP, force) on every isometric trial; trials that are not used, are
/// outliers, or lack an EDC peak are left out.
struct GripPeakStatistics {
  Anova fdp_vs_edc;
  Correlation pearson[3][3], spearman[3][3];
  int full_trials = 0, trials = 0;  ///< 100 % trials in the ANOVA; trials in the correlations
};
GripPeakStatistics PeakStatistics(const std::vector<const GripTrialResult*>& trials);

/// §5.5.1's one-way ANOVA of the first-third peak frequencies, first group against last, per
/// channel (FDP, EDC) and method (FFT, smoothed Welch); NaN where a group has fewer than 2.
struct GripFatigueTest {
  Anova fft[2], welch[2];
};
GripFatigueTest FatigueTest(const std::vector<const GripTrialResult*>& first, const std::vector<const GripTrialResult*>& last);

struct GripCalibration {
  std::string participant;
  IntensityRange fdp, edc, force;  ///< the session's normalisation ranges (force in N)
  GripFit fit;                     ///< ParticipantError::participant is the trial index
  std::vector<GripSample> isometric, exercise;  ///< normalised (FDP, force) pairs, participant = trial index
  std::vector<GripTrialResult> trials;
  double validation_rmse = 0, validation_sd = 0;  ///< over the exercise trials (NaN without any)
  GripPeakStatistics peaks;        ///< §5.4.1, Table 5.4
  /// §5.5.1: first against last `fatigue_trials` 100 % trials.
  GripFatigueTest fatigue;
  std::vector<int> fatigue_first, fatigue_last;  ///< trial indices in each group
  std::vector<GripPartSpectrum> spectra;
  std::vector<std::string> warnings;  ///< session-level: too few trials for a statistic, …
};

/// Throws std::invalid_argument (with the session file) only when nothing can be calibrated:
/// no usable isometric trial, or a range that is empty for FDP or the force.
GripCalibration CalibrateGrip(const GripSession& session, const GripCalibrationOptions& options = {});

const char* ToString(GripTrialKind kind);

}  // namespace msk
