#pragma once
/// @file
/// A grip calibration session on disk (docs/grip_study.md): `session.json` lists the trials in
/// the order they were recorded, each with its kind, instructed level, cue, hold and data files
/// (raw sEMG and dynamometer force, .sto/.mot or CSV with a time column); and what `msk-emg
/// session` writes from it: the grip model with the session's normalisation ranges
/// (`grip_model.json`, which msk-emg apply-grip and msk-trial read), the tables and a report.

#include <string>

#include "msk/emg/grip_calibration.hpp"
#include "msk/io/atomic_file.hpp"

namespace msk {

/// Reads the manifest and every trial's data. A malformed manifest throws ParseError naming
/// the file and the key; a trial whose data file is missing or unreadable is kept with its
/// `problem` set (the message names the file and line), so that the rest of the session can
/// still be analysed.
GripSession ReadGripSession(const std::string& manifest_path);

/// The manifest of `session` with its data files named relative to the manifest's folder
/// (GripTrial::emg_file, grip_file as given).
void WriteGripSessionManifest(std::ostream& out, const GripSession& session);

/// The grip model and the ranges it is expressed in, as msk-trial needs them to turn a new
/// trial's FDP or grip force into an activation.
struct GripCalibrationFile {
  std::string participant;
  GripModel model;
  std::string fdp_channel = "FDP", edc_channel = "EDC";
  IntensityRange fdp, edc, force;  ///< RMS (signal units) and N
  GripCalibrationOptions options;  ///< the envelope, trim and RMS settings the ranges were made with
};

/// Throws ParseError naming the file and the field. Accepts a plain grip model (fit-grip's)
/// only where the ranges are not needed: `require_ranges` false.
GripCalibrationFile ReadGripCalibration(const std::string& path, bool require_ranges = true);

/// Stages into `folder`: grip_model.json, trials.csv, samples.csv, fatigue.csv, spectra.csv,
/// statistics.csv and report.md (scripts/plot_grip_session.py adds plots and links them).
void StageGripCalibration(StagedOutputs& out, const std::string& folder, const GripSession& session, const GripCalibration& cal,
                          const GripCalibrationOptions& options);

/// The one-page Markdown report of a calibration.
std::string GripCalibrationReport(const GripSession& session, const GripCalibration& cal);

/// A calibration back from the folder StageGripCalibration wrote (grip_model.json and
/// samples.csv): enough to pool it into a cohort. Throws ParseError naming the file.
GripCalibration ReadGripCalibrationFolder(const std::string& folder);

/// Stages the cohort's cohort.json, cohort_statistics.csv and cohort_report.md into `folder`.
void StageGripCohort(StagedOutputs& out, const std::string& folder, const struct GripCohort& cohort);

}  // namespace msk
