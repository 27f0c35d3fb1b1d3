#include "msk/io/grip_session_file.hpp"

#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/core/number_text.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/grip_cohort.hpp"
#include "msk/io/csv_file.hpp"
#include "msk/io/grip_model_file.hpp"
#include "msk/io/storage_file.hpp"

namespace msk {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ReadJson(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ParseError(path, "cannot open");
  try {
    return json::parse(f);
  } catch (const json::exception& e) {
    throw ParseError(path, std::string("not JSON: ") + e.what());
  }
}

double Number(const json& j, const std::string& key, const std::string& file, const std::string& where) {
  if (!j.contains(key)) throw ParseError(file, "\"" + where + key + "\" is missing");
  if (!j.at(key).is_number()) throw ParseError(file, "\"" + where + key + "\" must be a number");
  const double v = j.at(key).get<double>();
  if (!std::isfinite(v)) throw ParseError(file, "\"" + where + key + "\" must be finite");
  return v;
}

std::string String(const json& j, const std::string& key, const std::string& file, const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_string()) throw ParseError(file, "\"" + where + key + "\" must be a string");
  return j.at(key).get<std::string>();
}

// Raw sEMG or grip force: .sto/.mot, or CSV with a `time` or `t` column. The time must increase
// uniformly (the spectra and the RMS windows assume one sampling rate).
Table ReadSeries(const std::string& path, bool uniform) {
  Table t;
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".csv") {
    const CsvTable c = ReadCsv(path);
    int tc = c.FindColumn("time");
    if (tc < 0) tc = c.FindColumn("t");
    if (tc < 0) throw ParseError(path, 1, 0, "no time column ('time' or 't')");
    t.time = c.values.col(tc);
    t.values.resize(c.values.rows(), c.values.cols() - 1);
    for (int k = 0, out = 0; k < static_cast<int>(c.labels.size()); ++k)
      if (k != tc) {
        t.labels.push_back(c.labels[static_cast<size_t>(k)]);
        t.values.col(out++) = c.values.col(k);
      }
  } else {
    t = ReadStorage(path);
  }
  const Eigen::Index n = t.time.size();
  if (n < 2) throw ParseError(path, "needs at least 2 samples");
  const double dt = (t.time[n - 1] - t.time[0]) / static_cast<double>(n - 1);
  for (Eigen::Index k = 1; k < n; ++k) {
    if (!(t.time[k] > t.time[k - 1]))
      throw ParseError(path, 0, 0, "time must increase: sample " + std::to_string(k + 1) + " does not come after the one before");
    if (uniform && std::abs(t.time[k] - t.time[k - 1] - dt) > 1e-3 * dt)
      throw ParseError(path, 0, 0, "time is not uniformly sampled at sample " + std::to_string(k + 1));
  }
  if (!t.values.allFinite()) throw ParseError(path, "holds a value that is not a finite number");
  return t;
}

std::string Fmt(double v, int digits = 4) { return std::isnan(v) ? "–" : base::FormatSignificant(v, digits); }

json RangeJson(const IntensityRange& r) { return {{"min", r.min}, {"max", r.max}}; }

void PutModel(json& j, const GripModel& m) {
  j["knee_force"] = m.knee_force;
  j["knee_activation"] = m.knee_activation;
  j["slope_low"] = m.slope_low;
  j["slope_high"] = m.slope_high;
}

// statistics.csv's rows. test: 0 FDP-vs-EDC ANOVA, 1 fatigue FFT ANOVA, 2 fatigue Welch ANOVA
// (which: channel 0 FDP, 1 EDC), 3 Pearson, 4 Spearman (which: 3a + b, a < b; 0 EDC, 1 FDP,
// 2 force).
CsvTable StatisticsTable(const GripPeakStatistics& peaks, const GripFatigueTest& fatigue) {
  std::vector<std::vector<double>> rows;
  auto anova = [&](double test, double which, const Anova& a) { rows.push_back({test, which, a.F, a.p, double(a.df_between), double(a.df_within)}); };
  anova(0, 0, peaks.fdp_vs_edc);
  for (int ch = 0; ch < 2; ++ch) {
    anova(1, ch, fatigue.fft[ch]);
    anova(2, ch, fatigue.welch[ch]);
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      rows.push_back({3, double(3 * a + b), peaks.pearson[a][b].r, peaks.pearson[a][b].p, 0, 0});
      rows.push_back({4, double(3 * a + b), peaks.spearman[a][b].r, peaks.spearman[a][b].p, 0, 0});
    }
  return CsvTableFromRows({"test", "which", "statistic", "p", "df_between", "df_within"}, rows);
}

// Table 5.4's layout: Pearson above the diagonal, Spearman below.
void CorrelationTable(std::ostream& r, const GripPeakStatistics& peaks) {
  r << "| | EDC | FDP | grip force |\n|---|---|---|---|\n";
  const char* names[3] = {"EDC", "FDP", "grip force"};
  for (int a = 0; a < 3; ++a) {
    r << "| " << names[a];
    for (int b = 0; b < 3; ++b) r << " | " << (a == b ? "" : Fmt(a < b ? peaks.pearson[a][b].r : peaks.spearman[a][b].r));
    r << " |\n";
  }
}

void FatigueTable(std::ostream& r, const GripFatigueTest& fatigue, const std::string& fdp, const std::string& edc) {
  r << "| channel | method | F | p |\n|---|---|---|---|\n";
  for (int ch = 0; ch < 2; ++ch)
    for (int m = 0; m < 2; ++m) {
      const Anova& a = (m == 0 ? fatigue.fft : fatigue.welch)[ch];
      r << "| " << (ch == 0 ? fdp : edc) << " | " << (m == 0 ? "FFT" : "Welch, Gaussian-smoothed") << " | F(" << a.df_between << ", " << a.df_within
        << ") = " << Fmt(a.F) << " | " << Fmt(a.p) << " |\n";
    }
}

IntensityRange ReadRange(const json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key) || !j.at(key).is_object()) throw ParseError(file, "\"normalisation." + key + "\" is missing");
  const json& r = j.at(key);
  IntensityRange out{Number(r, "min", file, "normalisation." + key + "."), Number(r, "max", file, "normalisation." + key + ".")};
  if (!(out.max > out.min)) throw ParseError(file, "\"normalisation." + key + "\": max must exceed min");
  return out;
}

}  // namespace

GripSession ReadGripSession(const std::string& path) {
  const json j = ReadJson(path);
  if (!j.is_object()) throw ParseError(path, "a grip session manifest is a JSON object");
  GripSession s;
  s.file = path;
  s.participant = j.value("participant", fs::path(path).parent_path().filename().string());
  if (j.contains("channels")) {
    const json& c = j.at("channels");
    if (!c.is_object()) throw ParseError(path, "\"channels\" must be an object {\"fdp\": …, \"edc\": …}");
    s.fdp_channel = String(c, "fdp", path, "channels.");
    s.edc_channel = String(c, "edc", path, "channels.");
  }
  if (j.contains("rest_window_s")) {
    const json& r = j.at("rest_window_s");
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number() || !(r[1].get<double>() > r[0].get<double>()))
      throw ParseError(path, "\"rest_window_s\" must be [from, to] in seconds with to > from");
    s.rest_from = r[0].get<double>();
    s.rest_to = r[1].get<double>();
  }
  if (!j.contains("trials") || !j.at("trials").is_array() || j.at("trials").empty())
    throw ParseError(path, "\"trials\" must be a non-empty array");
  const fs::path dir = fs::path(path).parent_path();
  size_t index = 0;
  for (const json& t : j.at("trials")) {
    const std::string where = "trials[" + std::to_string(index++) + "].";
    if (!t.is_object()) throw ParseError(path, "\"" + where.substr(0, where.size() - 1) + "\" must be an object");
    GripTrial trial;
    trial.name = String(t, "name", path, where);
    const std::string kind = String(t, "kind", path, where);
    if (kind == "isometric") trial.kind = GripTrialKind::kIsometric;
    else if (kind == "exercise") trial.kind = GripTrialKind::kExercise;
    else throw ParseError(path, "\"" + where + "kind\" is '" + kind + "'; expected isometric or exercise");
    trial.level = Number(t, "level", path, where);
    if (!(trial.level > 0 && trial.level <= 1)) throw ParseError(path, "\"" + where + "level\" must be a fraction of MVC in (0, 1]");
    trial.cue = Number(t, "cue_s", path, where);
    trial.hold = Number(t, "hold_s", path, where);
    if (!(trial.hold > 0)) throw ParseError(path, "\"" + where + "hold_s\" must be positive");
    trial.emg_file = String(t, "emg", path, where);
    trial.grip_file = String(t, "grip", path, where);
    for (const auto& [file, table, uniform] : {std::tuple{trial.emg_file, &trial.emg, true}, std::tuple{trial.grip_file, &trial.grip, false}}) {
      if (!trial.problem.empty()) break;
      const std::string full = (dir / file).string();
      if (!fs::exists(full)) {
        trial.problem = full + ": no such file";
        break;
      }
      try {
        *table = ReadSeries(full, uniform);
      } catch (const std::exception& e) {
        trial.problem = e.what();
      }
    }
    s.trials.push_back(std::move(trial));
  }
  return s;
}

void WriteGripSessionManifest(std::ostream& out, const GripSession& s) {
  json j;
  j["format"] = "msk grip calibration session 1";
  j["participant"] = s.participant;
  j["channels"] = {{"fdp", s.fdp_channel}, {"edc", s.edc_channel}};
  j["rest_window_s"] = {s.rest_from, s.rest_to};
  j["trials"] = json::array();
  for (const GripTrial& t : s.trials)
    j["trials"].push_back({{"name", t.name}, {"kind", ToString(t.kind)}, {"level", t.level}, {"cue_s", t.cue}, {"hold_s", t.hold},
                           {"emg", t.emg_file}, {"grip", t.grip_file}});
  out << j.dump(2) << "\n";
}

GripCalibrationFile ReadGripCalibration(const std::string& path, bool require_ranges) {
  GripCalibrationFile c;
  c.model = ReadGripModel(path);
  const json j = ReadJson(path);
  c.participant = j.value("participant", "");
  if (!j.contains("normalisation")) {
    if (require_ranges)
      throw ParseError(path, "has no \"normalisation\" ranges: it is a bare grip model; msk-emg session writes the ranges with the model");
    return c;
  }
  const json& n = j.at("normalisation");
  if (!n.is_object()) throw ParseError(path, "\"normalisation\" must be an object");
  c.fdp_channel = n.value("fdp_channel", c.fdp_channel);
  c.edc_channel = n.value("edc_channel", c.edc_channel);
  c.fdp = ReadRange(n, "fdp", path);
  c.force = ReadRange(n, "force_N", path);
  if (n.contains("edc") && n.at("edc").is_object() && n.at("edc").contains("min") && n.at("edc").at("min").is_number()) c.edc = ReadRange(n, "edc", path);
  c.options.envelope.order = static_cast<int>(n.value("envelope_order", 4));
  c.options.envelope.cutoff_hz = n.value("envelope_cutoff_hz", 4.0);
  c.options.trim = n.value("trim_s", 0.5);
  c.options.rms_window = n.value("rms_window_s", 0.25);
  c.options.rms_hop = n.value("rms_hop_s", 0.05);
  return c;
}

std::string GripCalibrationReport(const GripSession& s, const GripCalibration& c) {
  std::ostringstream r;
  int used = 0, problems = 0;
  for (const auto& t : c.trials) (t.used ? used : problems) += 1;
  r << "# Grip calibration: " << (s.participant.empty() ? s.file : s.participant) << "\n\n"
    << c.trials.size() << " trials, " << used << " used, " << problems << " left out (thesis §5.3–5.5.1).\n\n"
    << "## Normalisation (§5.3.4)\n\n"
    << "Quietest 0.25 s RMS window of the relaxed hold (" << s.rest_from << "–" << s.rest_to << " s) to the loudest of any trial.\n\n"
    << "| channel | min | max |\n|---|---|---|\n"
    << "| " << s.fdp_channel << " | " << Fmt(c.fdp.min) << " | " << Fmt(c.fdp.max) << " |\n"
    << "| " << s.edc_channel << " | " << Fmt(c.edc.min) << " | " << Fmt(c.edc.max) << " |\n"
    << "| grip force (N) | " << Fmt(c.force.min) << " | " << Fmt(c.force.max) << " |\n\n"
    << "## Grip model (§5.3.5, §5.4.2)\n\n"
    << "F = " << Fmt(c.fit.model.knee_force) << " + s (E − E_k): E_k = " << Fmt(c.fit.model.knee_activation) << ", s_low = "
    << Fmt(c.fit.model.slope_low) << ", s_high = " << Fmt(c.fit.model.slope_high) << ".\n\n"
    << "Fit on " << c.isometric.size() << " isometric window pairs: per-trial RMSE " << Fmt(c.fit.mean_rmse) << " ± " << Fmt(c.fit.sd_rmse);
  if (c.fit.outliers.empty()) {
    r << "; no outlier trial.\n";
  } else {
    r << "; outlier trials (RMSE beyond the others' mean by 3 SD), left out:";
    for (int k : c.fit.outliers) r << " " << c.trials[static_cast<size_t>(k)].name;
    r << ".\n";
  }
  r << "Validation on the exercise trials: RMSE " << Fmt(c.validation_rmse) << " ± " << Fmt(c.validation_sd)
    << " (thesis, cohort: μ = 0.2035, σ = 0.1207).\n\n"
    << "## Trials\n\n| trial | kind | level | used | samples | peak FDP | peak force (N) | RMSE | why not used |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : c.trials)
    r << "| " << t.name << " | " << ToString(t.kind) << " | " << Fmt(100 * t.level, 3) << " % | " << (t.used ? (t.outlier ? "outlier" : "yes") : "no")
      << " | " << t.samples << " | " << (t.used ? Fmt(t.peak_fdp) : "–") << " | " << (t.used ? Fmt(t.peak_force_newton) : "–") << " | "
      << Fmt(t.rmse) << " | " << t.problem << " |\n";
  r << "\n## FDP and EDC (§5.4.1)\n\n100 % isometric trials' peaks: F(" << c.peaks.fdp_vs_edc.df_between << ", " << c.peaks.fdp_vs_edc.df_within
    << ") = " << Fmt(c.peaks.fdp_vs_edc.F) << ", p = " << Fmt(c.peaks.fdp_vs_edc.p) << " (thesis, cohort: F(1, 54) = 1.0570, p = 0.3085).\n\n"
    << "Correlations of the isometric trials' peaks (Pearson above the diagonal, Spearman below; Table 5.4):\n\n";
  CorrelationTable(r, c.peaks);
  r << "\n## Fatigue (§5.5.1)\n\nPeak frequency of the first third (from 0.5 s after the cue) of the first and last two 100 % trials";
  if (!c.fatigue_first.empty()) {
    r << " (";
    for (int k : c.fatigue_first) r << c.trials[static_cast<size_t>(k)].name << " ";
    r << "against";
    for (int k : c.fatigue_last) r << " " << c.trials[static_cast<size_t>(k)].name;
    r << ")";
  }
  r << ":\n\n";
  FatigueTable(r, c.fatigue, s.fdp_channel, s.edc_channel);
  r << "\nOne participant's two against two trials leave F(1, 2), which detects only large shifts; `msk-emg cohort` pools the "
       "participants as the thesis did (F(1, 38) for ten).\n";
  if (!c.warnings.empty()) {
    r << "\n## Warnings\n\n";
    for (const auto& w : c.warnings) r << "- " << w << "\n";
  }
  return r.str();
}

void StageGripCalibration(StagedOutputs& out, const std::string& folder, const GripSession& s, const GripCalibration& c,
                          const GripCalibrationOptions& o) {
  auto path = [&](const char* name) { return (fs::path(folder) / name).string(); };
  json j;
  j["model"] = "Woods & Bigland-Ritchie two-element, piecewise linear force(activation), range-normalised";
  j["participant"] = s.participant;
  PutModel(j, c.fit.model);
  json norm = {{"fdp_channel", s.fdp_channel}, {"edc_channel", s.edc_channel}, {"fdp", RangeJson(c.fdp)}, {"force_N", RangeJson(c.force)},
               {"envelope_order", o.envelope.order}, {"envelope_cutoff_hz", o.envelope.cutoff_hz}, {"trim_s", o.trim},
               {"rms_window_s", o.rms_window}, {"rms_hop_s", o.rms_hop}, {"rest_window_s", {s.rest_from, s.rest_to}}};
  if (std::isfinite(c.edc.min)) norm["edc"] = RangeJson(c.edc);
  j["normalisation"] = norm;
  j["fit"] = {{"samples", c.isometric.size()}, {"rmse", c.fit.rmse}, {"mean_trial_rmse", c.fit.mean_rmse}, {"sd_trial_rmse", c.fit.sd_rmse},
              {"outlier_rule_sd", o.fit.outlier_sd}};
  j["fit"]["outlier_trials"] = json::array();
  for (int k : c.fit.outliers) j["fit"]["outlier_trials"].push_back(c.trials[static_cast<size_t>(k)].name);
  if (std::isfinite(c.validation_rmse)) j["validation"] = {{"mean_trial_rmse", c.validation_rmse}, {"sd_trial_rmse", std::isfinite(c.validation_sd) ? c.validation_sd : 0.0}};
  // Per trial, what a cohort pools (msk-emg cohort reads it back): NaN (not computed) as null.
  auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  j["trials"] = json::array();
  for (const auto& t : c.trials) {
    json e = {{"name", t.name},
              {"kind", ToString(t.kind)},
              {"level", t.level},
              {"used", t.used},
              {"outlier", t.outlier},
              {"samples", t.samples},
              {"peak_fdp", number(t.peak_fdp)},
              {"peak_edc", number(t.peak_edc)},
              {"peak_force", number(t.peak_force)},
              {"peak_force_N", number(t.peak_force_newton)},
              {"rmse", number(t.rmse)},
              {"fft_peak_hz", {number(t.fft_peak_hz[0]), number(t.fft_peak_hz[1])}},
              {"welch_peak_hz", {number(t.welch_peak_hz[0]), number(t.welch_peak_hz[1])}}};
    if (!t.problem.empty()) e["problem"] = t.problem;
    j["trials"].push_back(e);
  }
  j["fatigue_trials"] = {{"first", c.fatigue_first}, {"last", c.fatigue_last}};
  out.Stage(path("grip_model.json"), [j](std::ostream& f) { f << j.dump(2) << "\n"; });

  std::vector<std::vector<double>> trials, samples, fatigue, spectra;
  for (size_t k = 0; k < c.trials.size(); ++k) {
    const auto& t = c.trials[k];
    trials.push_back({double(k), t.kind == GripTrialKind::kIsometric ? 0.0 : 1.0, t.level, t.used ? 1.0 : 0.0, t.outlier ? 1.0 : 0.0,
                      double(t.samples), t.peak_fdp, t.peak_edc, t.peak_force, t.peak_force_newton, t.rmse, t.fft_peak_hz[0],
                      t.welch_peak_hz[0], t.fft_peak_hz[1], t.welch_peak_hz[1]});
  }
  for (const auto* set : {&c.isometric, &c.exercise})
    for (const GripSample& x : *set) {
      const auto& t = c.trials[static_cast<size_t>(x.participant)];
      samples.push_back({double(x.participant), t.kind == GripTrialKind::kIsometric ? 0.0 : 1.0, t.level, t.outlier ? 1.0 : 0.0, x.activation, x.force});
    }
  for (size_t g = 0; g < 2; ++g)
    for (int k : g == 0 ? c.fatigue_first : c.fatigue_last) {
      const auto& t = c.trials[static_cast<size_t>(k)];
      fatigue.push_back({double(g), double(k), t.fft_peak_hz[0], t.welch_peak_hz[0], t.fft_peak_hz[1], t.welch_peak_hz[1]});
    }
  for (const GripPartSpectrum& p : c.spectra)
    for (Eigen::Index b = 0; b < p.frequency.size(); ++b) spectra.push_back({double(p.trial), double(p.part), p.frequency[b], p.fdp[b], p.edc[b]});
  auto stage = [&](const char* name, const std::vector<std::string>& labels, const std::vector<std::vector<double>>& rows) {
    out.Stage(path(name), [t = CsvTableFromRows(labels, rows)](std::ostream& f) { WriteCsv(f, t); });
  };
  stage("trials.csv", {"trial", "kind", "level", "used", "outlier", "samples", "peak_fdp", "peak_edc", "peak_force", "peak_force_N", "rmse",
                       "fft_peak_fdp_hz", "welch_peak_fdp_hz", "fft_peak_edc_hz", "welch_peak_edc_hz"},
        trials);
  stage("samples.csv", {"trial", "kind", "level", "outlier", "fdp", "force"}, samples);
  stage("fatigue.csv", {"group", "trial", "fft_peak_fdp_hz", "welch_peak_fdp_hz", "fft_peak_edc_hz", "welch_peak_edc_hz"}, fatigue);
  stage("spectra.csv", {"trial", "part", "freq_hz", "fdp_psd", "edc_psd"}, spectra);
  out.Stage(path("statistics.csv"), [t = StatisticsTable(c.peaks, c.fatigue)](std::ostream& f) { WriteCsv(f, t); });
  out.Stage(path("report.md"), [r = GripCalibrationReport(s, c)](std::ostream& f) { f << r; });
}

GripCalibration ReadGripCalibrationFolder(const std::string& folder) {
  const std::string model_path = (fs::path(folder) / "grip_model.json").string();
  const GripCalibrationFile file = ReadGripCalibration(model_path);
  const json j = ReadJson(model_path);
  GripCalibration c;
  c.participant = file.participant.empty() ? fs::path(folder).filename().string() : file.participant;
  c.fit.model = file.model;
  c.fdp = file.fdp;
  c.edc = file.edc;
  c.force = file.force;
  if (!j.contains("trials") || !j.at("trials").is_array()) throw ParseError(model_path, "\"trials\" must be an array");
  auto number = [](const json& v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN(); };
  for (const json& t : j.at("trials")) {
    GripTrialResult r;
    try {
      r.name = t.at("name").get<std::string>();
      r.kind = t.at("kind").get<std::string>() == "exercise" ? GripTrialKind::kExercise : GripTrialKind::kIsometric;
      r.level = t.at("level").get<double>();
      r.used = t.at("used").get<bool>();
      r.outlier = t.at("outlier").get<bool>();
      r.problem = t.value("problem", "");
      r.samples = t.at("samples").get<int>();
      r.peak_fdp = number(t.at("peak_fdp"));
      r.peak_edc = number(t.at("peak_edc"));
      r.peak_force = number(t.at("peak_force"));
      r.peak_force_newton = number(t.at("peak_force_N"));
      r.rmse = number(t.at("rmse"));
      for (size_t ch = 0; ch < 2; ++ch) {
        r.fft_peak_hz[ch] = number(t.at("fft_peak_hz").at(ch));
        r.welch_peak_hz[ch] = number(t.at("welch_peak_hz").at(ch));
      }
    } catch (const json::exception& e) {
      throw ParseError(model_path, std::string("\"trials\": ") + e.what());
    }
    c.trials.push_back(r);
  }
  const size_t n = c.trials.size();
  try {
    for (const char* group : {"first", "last"})
      for (const json& k : j.at("fatigue_trials").at(group)) {
        const int index = k.get<int>();
        if (index < 0 || static_cast<size_t>(index) >= n) throw ParseError(model_path, std::string("\"fatigue_trials.") + group + "\" names trial " + std::to_string(index) + " of " + std::to_string(n));
        (group[0] == 'f' ? c.fatigue_first : c.fatigue_last).push_back(index);
      }
  } catch (const json::exception& e) {
    throw ParseError(model_path, std::string("\"fatigue_trials\": ") + e.what());
  }
  const std::string samples_path = (fs::path(folder) / "samples.csv").string();
  const CsvTable t = ReadCsv(samples_path);
  for (const char* col : {"trial", "fdp", "force"})
    if (t.FindColumn(col) < 0) throw ParseError(samples_path, 1, 0, std::string("no column '") + col + "'");
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    const double v = t.values(r, t.FindColumn("trial"));
    if (!(v >= 0 && v < static_cast<double>(n) && v == std::floor(v)))
      throw ParseError(samples_path, static_cast<int>(r) + 2, t.FindColumn("trial") + 1, "trial " + std::to_string(v) + " is not one of grip_model.json's " + std::to_string(n) + " trials");
    const size_t k = static_cast<size_t>(v);
    const GripSample x{static_cast<int>(k), t.values(r, t.FindColumn("fdp")), t.values(r, t.FindColumn("force"))};
    (c.trials[k].kind == GripTrialKind::kIsometric ? c.isometric : c.exercise).push_back(x);
  }
  for (size_t k = 0; k < n; ++k)
    if (c.trials[k].outlier) c.fit.outliers.push_back(static_cast<int>(k));
  return c;
}

void StageGripCohort(StagedOutputs& out, const std::string& folder, const GripCohort& c) {
  auto path = [&](const char* name) { return (fs::path(folder) / name).string(); };
  json j;
  j["model"] = "Woods & Bigland-Ritchie two-element, fitted over the cohort's range-normalised isometric pairs";
  j["participants"] = c.participants;
  PutModel(j, c.fit.model);
  j["fit"] = {{"mean_participant_rmse", c.fit.mean_rmse}, {"sd_participant_rmse", c.fit.sd_rmse}};
  j["fit"]["outlier_participants"] = json::array();
  for (int k : c.fit.outliers) j["fit"]["outlier_participants"].push_back(c.participants[static_cast<size_t>(k)]);
  j["validation"] = {{"mean_participant_rmse", std::isfinite(c.validation_rmse) ? c.validation_rmse : 0.0},
                     {"sd_participant_rmse", std::isfinite(c.validation_sd) ? c.validation_sd : 0.0}};
  out.Stage(path("cohort.json"), [j](std::ostream& f) { f << j.dump(2) << "\n"; });
  out.Stage(path("cohort_statistics.csv"), [t = StatisticsTable(c.peaks, c.fatigue)](std::ostream& f) { WriteCsv(f, t); });
  std::ostringstream r;
  r << "# Grip cohort: " << c.participants.size() << " participants (thesis §5.4–5.5.1)\n\n"
    << "## Grip model over the cohort (§5.4.2)\n\nE_k = " << Fmt(c.fit.model.knee_activation) << ", s_low = " << Fmt(c.fit.model.slope_low)
    << ", s_high = " << Fmt(c.fit.model.slope_high) << "; per-participant RMSE " << Fmt(c.fit.mean_rmse) << " ± " << Fmt(c.fit.sd_rmse)
    << " (thesis μ = 0.1512, σ = 0.1207)";
  if (!c.fit.outliers.empty()) {
    r << "; outlier participants:";
    for (int k : c.fit.outliers) r << " " << c.participants[static_cast<size_t>(k)];
  }
  r << ".\n\nExercise trials: per-participant RMSE " << Fmt(c.validation_rmse) << " ± " << Fmt(c.validation_sd)
    << " (thesis μ = 0.2035, σ = 0.1207).\n\n| participant | fit RMSE | exercise RMSE |\n|---|---|---|\n";
  for (size_t k = 0; k < c.participants.size(); ++k) {
    double fit_rmse = NAN, val = NAN;
    for (const auto& e : c.fit.participants)
      if (e.participant == static_cast<int>(k)) fit_rmse = e.rmse;
    for (const auto& e : c.validation)
      if (e.participant == static_cast<int>(k)) val = e.rmse;
    r << "| " << c.participants[k] << " | " << Fmt(fit_rmse) << " | " << Fmt(val) << " |\n";
  }
  r << "\n## FDP and EDC (§5.4.1)\n\nF(" << c.peaks.fdp_vs_edc.df_between << ", " << c.peaks.fdp_vs_edc.df_within << ") = " << Fmt(c.peaks.fdp_vs_edc.F)
    << ", p = " << Fmt(c.peaks.fdp_vs_edc.p) << " (thesis F(1, 54) = 1.0570, p = 0.3085).\n\n";
  CorrelationTable(r, c.peaks);
  r << "\nPearson above the diagonal, Spearman below (thesis Table 5.4: Pearson EDC–FDP 0.5961, EDC–force 0.7280, FDP–force 0.7675).\n\n"
    << "## Fatigue (§5.5.1)\n\nFirst against last two 100 % trials of every participant (" << c.fatigue_first << " against " << c.fatigue_last
    << " trials), peak frequency of the first third:\n\n";
  FatigueTable(r, c.fatigue, "FDP", "EDC");
  r << "\nThesis: FFT F(1, 38) = 0.9943, p = 0.3250; Welch F(1, 38) < 0.001, p = 0.9823.\n";
  out.Stage(path("cohort_report.md"), [text = r.str()](std::ostream& f) { f << text; });
}

}  // namespace msk
