// msk-emg fit-grip | apply-grip: the grip-strength model (thesis §5.3.5) fitted on isometric
// samples and validated on exercise samples, saved as JSON; and applied to a grip-force trace,
// giving the FDP/EDC activations that msk-so --fix-activations holds.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/grip_model.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/csv_file.hpp"
#include "msk/io/grip_model_file.hpp"
#include "msk/io/storage_file.hpp"

namespace msk_emg {

std::string RunFitGrip(const Inputs& in) {
  const msk::CsvTable t = msk::ReadCsv(in.samples);
  auto col = [&](const char* name) {
    const int c = t.FindColumn(name);
    if (c < 0) throw msk::ParseError(in.samples, 1, 0, std::string("no column '") + name + "' (need participant, kind, activation, force)");
    return c;
  };
  const int cp = col("participant"), ck = col("kind"), ca = col("activation"), cf = col("force");
  std::vector<msk::GripSample> isometric, exercise;
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    const double participant = t.values(r, cp);
    if (!(participant == std::floor(participant) && std::abs(participant) <= 1e9))
      throw msk::ParseError(in.samples, static_cast<int>(r) + 2, cp + 1, "participant must be an integer id");
    const msk::GripSample s{static_cast<int>(participant), t.values(r, ca), t.values(r, cf)};
    const double kind = t.values(r, ck);
    if (kind == 0) isometric.push_back(s);
    else if (kind == 1) exercise.push_back(s);
    else throw msk::ParseError(in.samples, static_cast<int>(r) + 2, ck + 1, "kind must be 0 (isometric) or 1 (exercise)");
  }
  msk::GripFitOptions o;
  o.knee_force = in.knee_force;
  o.outlier_sd = in.outlier_sd;
  const msk::GripFit fit = msk::FitGripModel(isometric, o);
  nlohmann::json j;
  j["model"] = "Woods & Bigland-Ritchie two-element, piecewise linear force(activation)";
  j["knee_force"] = fit.model.knee_force;
  j["knee_activation"] = fit.model.knee_activation;
  j["slope_low"] = fit.model.slope_low;
  j["slope_high"] = fit.model.slope_high;
  j["fit"] = {{"samples", isometric.size()}, {"rmse", fit.rmse}, {"mean_participant_rmse", fit.mean_rmse},
              {"sd_participant_rmse", fit.sd_rmse}, {"outliers", fit.outliers}, {"outlier_rule_sd", in.outlier_sd}};
  for (const auto& e : fit.participants) j["fit"]["participants"].push_back({{"participant", e.participant}, {"samples", e.samples}, {"rmse", e.rmse}});
  std::string validation;
  if (!exercise.empty()) {
    std::vector<msk::GripSample> kept;
    for (const auto& s : exercise)
      if (std::find(fit.outliers.begin(), fit.outliers.end(), s.participant) == fit.outliers.end()) kept.push_back(s);
    const auto errors = msk::GripErrors(fit.model, kept);
    double mean = 0, ss = 0;
    for (const auto& e : errors) mean += e.rmse / errors.size();
    for (const auto& e : errors) ss += (e.rmse - mean) * (e.rmse - mean);
    const double sd = errors.size() > 1 ? std::sqrt(ss / (errors.size() - 1)) : 0;
    j["validation"] = {{"samples", kept.size()}, {"mean_participant_rmse", mean}, {"sd_participant_rmse", sd}};
    for (const auto& e : errors) j["validation"]["participants"].push_back({{"participant", e.participant}, {"samples", e.samples}, {"rmse", e.rmse}});
    validation = "; validation RMSE " + std::to_string(mean) + " ± " + std::to_string(sd);
  }
  msk::WriteFileAtomically(in.output, [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  std::string outliers;
  for (int p : fit.outliers) outliers += " " + std::to_string(p);
  return "knee at activation " + std::to_string(fit.model.knee_activation) + ", slopes " + std::to_string(fit.model.slope_low) + " / " +
         std::to_string(fit.model.slope_high) + "; fit RMSE " + std::to_string(fit.mean_rmse) + " ± " + std::to_string(fit.sd_rmse) +
         (outliers.empty() ? "; no outliers" : "; outlier participants:" + outliers) + validation;
}

}  // namespace msk_emg
