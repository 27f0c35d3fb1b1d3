#pragma once
// A simulated grip calibration session with known truth (docs/grip_study.md, thesis §5.3.1–5.3.3):
// one participant's true two-element grip relation, sEMG gains, electrode noise, baseline
// offsets and spectrum; 12 isometric trials (33/66/100 % of MVC, cycling) and 6 exercise trials
// with movement, each with a relaxed hold, a visual cue and a 5 s squeeze; raw FDP and EDC sEMG
// at 1 kHz and the dynamometer's grip force. Outliers (an FDP electrode that slipped) and
// fatigue (the spectrum sliding down over the session) can be planted. The coupled-trial
// simulator (trial/simulation.hpp) reads the same participant so that a trial's EMG is on the
// scale its calibration session measured.

#include <random>
#include <string>
#include <vector>

#include "msk/emg/grip_calibration.hpp"
#include "msk/emg/grip_model.hpp"

namespace trial {

/// The truth about one participant's forearm and electrodes.
struct GripParticipant {
  std::string id = "P01";
  /// Force (fraction of MVC) against activation (fraction of maximal drive): the knee at 30 %
  /// force; F(1) = 1.
  msk::GripModel grip{0.3, 0.42, 0.3 / 0.42, 0.7 / 0.58};
  double mvc = 400;                  ///< N
  double gain[2] = {1e-3, 0.6e-3};   ///< V RMS at full activation: FDP, EDC (the EDC's signal is smaller, §5.4.1)
  double edc_ratio = 0.9;            ///< EDC's activation relative to FDP's (co-contraction)
  double baseline[2] = {2e-4, -1e-4};  ///< V, the amplifier's offset
  double noise[2] = {1e-5, 1e-5};    ///< V RMS electrode noise
  double rest_activation = 0.03;     ///< holding the 0.516 kg dynamometer relaxed
  double spectrum_scale = 1;         ///< the sEMG band (40–150 Hz, 4 poles) multiplied by this
};

/// The cohort the participants are drawn around (thesis §5.3.5, Fig 5.11: knee near 30 %
/// force, slopes such that force reaches MVC at full drive; the thesis gives no per-participant
/// numbers, so the spread is ours, documented in docs/grip_study.md): E_k ~ N(0.42, 0.06)
/// clipped to [0.28, 0.6], s_low = (0.3/E_k)(1 + N(0, 0.08)), s_high = 0.7/(1 − E_k); MVC ~
/// N(400, 60) N; gains ~ U(0.6, 1.4) mV (FDP) and 0.4–1.0 mV (EDC); EDC/FDP drive 0.8–1.0;
/// spectrum scale ~ N(1, 0.05).
GripParticipant DrawGripParticipant(std::mt19937_64& rng, const std::string& id);

struct GripSessionSpec {
  std::string participant = "P01";
  unsigned seed = 1;
  double fatigue = 0;        ///< fractional drop of the sEMG spectrum from the first to the last trial
  int outliers = 0;          ///< 66 and 100 % isometric trials (at most 8) whose FDP electrode slipped (gain × 0.35)
  double duration = 9, cue = 3, hold = 5;  ///< s: recording, visual cue, squeeze held from the cue
  double emg_rate = 1000, force_rate = 100;  ///< Hz
  double level_spread = 0.08;  ///< relative spread of the force a participant produces without feedback
};

struct SimulatedGripSession {
  msk::GripSession session;        ///< trials in memory, files named as WriteGripSession writes them
  GripParticipant truth;
  std::vector<int> outlier_trials;  ///< indices of the planted outliers
  std::vector<double> realised_level;  ///< per trial: the force fraction actually held
};

/// Deterministic for a given spec (the participant is drawn from spec.seed).
SimulatedGripSession SimulateGripSession(const GripSessionSpec& spec);

/// session.json, one <trial>_emg.sto and <trial>_grip.sto per trial, and truth.json (the
/// participant, the planted outliers; msk-emg session never reads it); all or nothing.
void WriteGripSession(const SimulatedGripSession& s, const std::string& folder);

/// truth.json as written above (the coupled-trial simulator uses the participant).
GripParticipant ReadGripParticipant(const std::string& path);

/// A raw sEMG channel: baseline + gain · a(t) · c(t) + noise, c band-limited noise of unit RMS
/// in the participant's band; `activation` per sample.
Eigen::VectorXd SimulateEmgChannel(const GripParticipant& p, int channel, const Eigen::VectorXd& activation, double fs, double spectrum_scale,
                                   std::mt19937_64& rng);

}  // namespace trial
