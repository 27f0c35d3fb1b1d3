#pragma once
/// @file
/// A coupled human-arm/robot trial analysed end to end (docs/requirements.md §11): robot FK →
/// handle pose → the load on the hand from the force-torque readings → IK from the markers (the
/// hand pulled onto the handle) → ID with that load → EMG envelopes → FDP/EDC activation per
/// frame from the participant's calibration → static optimisation with them held → pHRIP intent when a model
/// is given → a Markdown report, every stage checked against the truth a simulated trial
/// (phri-sim) carries. msk-trial is its command line.

#include <string>
#include <utility>
#include <vector>

#include "msk/core/table.hpp"

namespace trial {

struct TrialAnalysisOptions {
  /// Cutoff for the coordinates before ID and SO: Hz (negative: none) or "auto" (per coordinate,
  /// Winter's residual analysis). Of 1.5, 2, 2.5, 3 Hz and "auto", 2 Hz gave the smallest ID
  /// error on 30 simulated 1 mm-noise trials (docs/coupled_trial.md); a Fitts reach of 1.1–1.5 s
  /// lives below it. Per-coordinate cutoffs lose because a coordinate's torque also carries the
  /// others' accelerations (the mass matrix couples them), so one noisy coordinate spoils all.
  std::string lowpass = "2";
  /// The participant's own model (.osim, e.g. from msk-model thesis-arm) instead of the one the
  /// manifest names; the manifest's edits (thorax, locks, placeholder masses) still apply.
  std::string arm_model;
  bool free_thorax = false;        ///< else the thorax is held at its default pose
  bool handle_constraint = true;   ///< pull the hand onto the grip point the robot reports
  double handle_weight = 100;      ///< of that constraint, relative to a marker
  /// The participant's grip calibration (msk-emg session's grip_model.json); empty: the
  /// manifest's grip_calibration, and without either FDP/EDC are not held.
  std::string grip_calibration;
  std::string grip_source = "emg";  ///< emg (the trial's FDP, thesis §5.3.6) or force (the grip force through the grip model)
  std::string intent_model;        ///< pHRIP model file; none: no intent
  std::string intent_method = "force";  ///< force, trajectory or force-trajectory
  double intent_fraction = 0.3;    ///< of the movement observed
  int intent_samples = 0;          ///< posterior samples: their mean and 95 % band in intent.sto (0: the mean only)
};

struct TrialAnalysis {
  std::string hand_body;        ///< the body the hand load acts on
  msk::Table hand_load;         ///< the load's data (for its ExternalLoads setup)
  msk::Table coordinates;       ///< IK, degrees
  msk::Table generalized_forces;
  msk::Table activations;       ///< SO
  msk::Table emg_envelopes;     ///< empty without EMG
  msk::Table intent;            ///< empty without an intent model
  std::string report;           ///< Markdown
  std::vector<std::pair<bool, std::string>> checks;  ///< pass, what
  int ik_failed = 0, so_failed = 0;
  double seconds = 0;
};

/// Throws msk::ParseError / phri::ParseError naming the file for bad inputs.
TrialAnalysis AnalyseTrial(const std::string& manifest_path, const TrialAnalysisOptions& options);

/// Writes the analysis into `folder`, all files or none: hand_load_ExternalLoads.xml and its
/// data, ik.mot, id.sto, StaticOptimization_activation.sto, emg_envelopes.sto and intent.sto
/// when there are any, report.md. Returns the report's path.
std::string WriteTrialAnalysis(const TrialAnalysis& analysis, const std::string& folder);

}  // namespace trial
