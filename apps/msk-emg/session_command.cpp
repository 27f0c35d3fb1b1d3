// msk-emg session | cohort: a participant's grip calibration session analysed end to end (thesis
// §5.3.4–5.5.1; libmsk/emg/grip_calibration), and the participants' calibrations pooled as the
// thesis pools its cohort (libmsk/emg/grip_cohort).

#include <filesystem>

#include "commands.hpp"
#include "base/core/number_text.hpp"
#include "msk/emg/grip_cohort.hpp"
#include "msk/io/grip_session_file.hpp"

namespace msk_emg {
namespace {

std::string Num(double v) { return base::FormatSignificant(v, 4); }

}  // namespace

int RunSession(const Inputs& in, std::string& summary) {
  const msk::GripSession session = msk::ReadGripSession(in.manifest);
  msk::GripCalibrationOptions o;
  o.fit.outlier_sd = in.outlier_sd;
  o.range_top = in.range_top == "loudest" ? msk::RangeTop::kLoudestWindow : msk::RangeTop::kStrongestHold;
  const msk::GripCalibration cal = msk::CalibrateGrip(session, o);
  std::filesystem::create_directories(in.output);
  msk::StagedOutputs out;
  msk::StageGripCalibration(out, in.output, session, cal, o);
  out.Commit();
  int used = 0;
  std::string problems, outliers;
  for (const auto& t : cal.trials) {
    used += t.used;
    if (!t.problem.empty()) problems += (problems.empty() ? "" : "; ") + t.name + ": " + t.problem;
    if (t.outlier) outliers += " " + t.name;
  }
  summary = std::to_string(cal.trials.size()) + " trials, " + std::to_string(used) + " used; grip model knee " + Num(cal.fit.model.knee_activation) +
            ", slopes " + Num(cal.fit.model.slope_low) + " / " + Num(cal.fit.model.slope_high) + (outliers.empty() ? "; no outlier trial" : "; outlier trials:" + outliers) +
            "; exercise RMSE " + Num(cal.validation_rmse) + " (thesis 0.2035); wrote " + std::to_string(out.paths().size()) + " files in " + in.output;
  if (problems.empty()) return 0;
  summary += "; left out: " + problems;
  return 1;
}

std::string RunCohort(const Inputs& in) {
  std::vector<msk::GripCalibration> members;
  for (const std::string& dir : in.sessions) members.push_back(msk::ReadGripCalibrationFolder(dir));
  msk::GripFitOptions fit;
  fit.outlier_sd = in.outlier_sd;
  const msk::GripCohort cohort = msk::PoolGripCalibrations(members, fit);
  std::filesystem::create_directories(in.output);
  msk::StagedOutputs out;
  msk::StageGripCohort(out, in.output, cohort);
  out.Commit();
  return std::to_string(members.size()) + " participants; cohort knee " + Num(cohort.fit.model.knee_activation) + "; exercise RMSE " +
         Num(cohort.validation_rmse) + " ± " + Num(cohort.validation_sd) + " (thesis 0.2035 ± 0.1207); fatigue (Welch, FDP) F(" +
         std::to_string(cohort.fatigue.welch[0].df_between) + ", " + std::to_string(cohort.fatigue.welch[0].df_within) + ") = " +
         Num(cohort.fatigue.welch[0].F) + ", p = " + Num(cohort.fatigue.welch[0].p) + "; wrote " + in.output + "/cohort_report.md";
}

}  // namespace msk_emg
