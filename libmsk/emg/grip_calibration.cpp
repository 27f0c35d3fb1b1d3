#include "msk/emg/grip_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "base/core/number_text.hpp"
#include "msk/emg/fft.hpp"

namespace msk {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Fmt(double v, int digits = 3) { return base::FormatSignificant(v, digits); }

// Samples per second of a uniformly sampled table (checked by the readers).
double Rate(const Table& t) { return (t.num_frames() - 1) / (t.time[t.num_frames() - 1] - t.time[0]); }

// One trial's RMS windows (§5.3.4) on the trimmed raw signal, times from the trial's start,
// and the mean grip force over each window.
struct Windows {
  RmsTrace channel[2];  // FDP, EDC
  Eigen::VectorXd force;
};

Windows TrialWindows(const Table& emg, const Table& grip, const int col[2], const GripCalibrationOptions& o) {
  Windows w;
  const double fs = Rate(emg), t0 = emg.time[0];
  const SampleRange keep = TrimEnds(emg.num_frames(), fs, o.trim);
  const int window = static_cast<int>(std::lround(o.rms_window * fs)), hop = static_cast<int>(std::lround(o.rms_hop * fs));
  if (keep.count < window) throw std::invalid_argument("shorter than one RMS window after trimming");
  for (int c = 0; c < 2; ++c) {
    // The amplifier's DC offset is no muscle activity: the trial's mean is removed first.
    const Eigen::VectorXd x = emg.values.col(col[c]).array() - emg.values.col(col[c]).mean();
    const RmsWindows r = SlidingRms(x.segment(keep.first, keep.count), window, hop);
    RmsTrace& t = w.channel[c];
    t.start = ((r.start.cast<double>().array() + keep.first) / fs).matrix();
    t.end = (t.start.array() + window / fs).matrix();
    t.rms = r.rms;
  }
  // The dynamometer's reading averaged over each window (11 points across it).
  const RmsTrace& t = w.channel[0];
  w.force.resize(t.rms.size());
  for (Eigen::Index k = 0; k < t.rms.size(); ++k) {
    double sum = 0;
    for (int i = 0; i <= 10; ++i) sum += grip.ValueAt(0, t0 + t.start[k] + (t.end[k] - t.start[k]) * i / 10.0);
    w.force[k] = sum / 11;
  }
  return w;
}

// Pearson/Spearman without throwing on a constant or short input: NaN instead.
template <class F>
Correlation SafeCorrelation(F f, const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  try {
    return f(x, y);
  } catch (const std::invalid_argument&) {
    return {kNaN, kNaN};
  }
}

Eigen::VectorXd ToVector(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }


}  // namespace

GripPeakStatistics PeakStatistics(const std::vector<const GripTrialResult*>& trials) {
  GripPeakStatistics st;
  std::vector<double> fdp100, edc100, peaks[3];
  for (const GripTrialResult* r : trials) {
    if (!r->used || r->outlier || r->kind != GripTrialKind::kIsometric || std::isnan(r->peak_edc)) continue;
    if (r->level >= 0.999) {
      fdp100.push_back(r->peak_fdp);
      edc100.push_back(r->peak_edc);
    }
    peaks[0].push_back(r->peak_edc);
    peaks[1].push_back(r->peak_fdp);
    peaks[2].push_back(r->peak_force);
  }
  st.full_trials = static_cast<int>(fdp100.size());
  st.trials = static_cast<int>(peaks[0].size());
  st.fdp_vs_edc = {kNaN, kNaN, 1, 0};
  if (fdp100.size() >= 2) st.fdp_vs_edc = OneWayAnova({ToVector(fdp100), ToVector(edc100)});
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      st.pearson[a][b] = SafeCorrelation(Pearson, ToVector(peaks[a]), ToVector(peaks[b]));
      st.spearman[a][b] = SafeCorrelation(Spearman, ToVector(peaks[a]), ToVector(peaks[b]));
    }
  return st;
}

GripFatigueTest FatigueTest(const std::vector<const GripTrialResult*>& first, const std::vector<const GripTrialResult*>& last) {
  GripFatigueTest t;
  for (int c = 0; c < 2; ++c)
    for (int m = 0; m < 2; ++m) {
      Anova& a = (m == 0 ? t.fft : t.welch)[c];
      a = {kNaN, kNaN, 1, 0};
      std::vector<double> groups[2];
      for (int g = 0; g < 2; ++g)
        for (const GripTrialResult* r : g == 0 ? first : last) {
          const double v = (m == 0 ? r->fft_peak_hz : r->welch_peak_hz)[c];
          if (std::isfinite(v)) groups[g].push_back(v);
        }
      if (groups[0].size() >= 2 && groups[1].size() >= 2) a = OneWayAnova({ToVector(groups[0]), ToVector(groups[1])});
    }
  return t;
}

const char* ToString(GripTrialKind kind) { return kind == GripTrialKind::kIsometric ? "isometric" : "exercise"; }

GripCalibration CalibrateGrip(const GripSession& s, const GripCalibrationOptions& o) {
  GripCalibration cal;
  cal.participant = s.participant;
  const size_t nt = s.trials.size();
  cal.trials.resize(nt);
  std::vector<int> cols(2 * nt, -1);
  std::vector<double> sd[2];
  std::vector<Eigen::Vector2d> trial_sd(nt, Eigen::Vector2d::Constant(kNaN));
  // 1. What each trial holds: the channels, a grip force, enough samples.
  for (size_t k = 0; k < nt; ++k) {
    const GripTrial& t = s.trials[k];
    GripTrialResult& r = cal.trials[k];
    r.name = t.name;
    r.kind = t.kind;
    r.level = t.level;
    r.rmse = kNaN;
    for (double* v : {r.fft_peak_hz, r.welch_peak_hz}) v[0] = v[1] = kNaN;
    if (!t.problem.empty()) {
      r.problem = t.problem;
      continue;
    }
    const int fdp = t.emg.FindColumn(s.fdp_channel), edc = t.emg.FindColumn(s.edc_channel);
    if (fdp < 0 || edc < 0) {
      r.problem = t.emg_file + ": no channel '" + (fdp < 0 ? s.fdp_channel : s.edc_channel) + "'";
      continue;
    }
    if (t.emg.num_frames() < 2 || t.grip.num_frames() < 2 || t.grip.num_columns() < 1) {
      r.problem = t.emg.num_frames() < 2 ? t.emg_file + ": fewer than 2 samples" : t.grip_file + ": no grip-force samples";
      continue;
    }
    cols[2 * k] = fdp;
    cols[2 * k + 1] = edc;
    for (int c = 0; c < 2; ++c) {
      const Eigen::VectorXd x = t.emg.values.col(cols[2 * k + c]);
      trial_sd[k][c] = std::sqrt((x.array() - x.mean()).square().mean());
      sd[c].push_back(trial_sd[k][c]);
    }
  }
  // 2. Flat-line channels (an electrode off the skin, §5.4.2): far quieter than the session's
  //    other trials. A flat FDP leaves the trial out; a flat EDC only its EDC statistics.
  const double median_sd[2] = {Median(sd[0]), Median(sd[1])};
  std::vector<bool> edc_ok(nt, false);
  for (size_t k = 0; k < nt; ++k) {
    GripTrialResult& r = cal.trials[k];
    if (cols[2 * k] < 0) continue;
    for (int c = 0; c < 2; ++c) {
      const bool flat = !(trial_sd[k][c] > o.flat_fraction * median_sd[c]) || trial_sd[k][c] == 0;
      const std::string name = c == 0 ? s.fdp_channel : s.edc_channel;
      const std::string why = name + " is a flat line (standard deviation " + Fmt(trial_sd[k][c]) + ", the session's median " +
                              Fmt(median_sd[c]) + ")";
      if (c == 0 && flat) r.problem = why;
      if (c == 1) {
        edc_ok[k] = !flat;
        if (flat) cal.warnings.push_back(r.name + ": " + why + "; left out of the EDC statistics");
      }
    }
  }
  // 3. RMS windows, and the session's ranges: FDP, EDC and force from the quietest window of
  //    the relaxed hold to the loudest of any trial (§5.3.4).
  std::vector<Windows> windows(nt);
  std::vector<RmsTrace> traces[2], force_traces;
  for (size_t k = 0; k < nt; ++k) {
    GripTrialResult& r = cal.trials[k];
    if (!r.problem.empty()) continue;
    const int col[2] = {cols[2 * k], cols[2 * k + 1]};
    try {
      windows[k] = TrialWindows(s.trials[k].emg, s.trials[k].grip, col, o);
    } catch (const std::invalid_argument& e) {
      r.problem = s.trials[k].emg_file + ": " + e.what();
      continue;
    }
    traces[0].push_back(windows[k].channel[0]);
    if (edc_ok[k]) traces[1].push_back(windows[k].channel[1]);
    force_traces.push_back({windows[k].channel[0].start, windows[k].channel[0].end, windows[k].force});
  }
  // The trial each trace came from (for its cue and hold).
  std::vector<size_t> owner[2];
  for (size_t k = 0; k < nt; ++k)
    if (cal.trials[k].problem.empty()) {
      owner[0].push_back(k);
      if (edc_ok[k]) owner[1].push_back(k);
    }
  auto range = [&](const std::vector<RmsTrace>& tr, const std::vector<size_t>& from, const std::string& what) {
    IntensityRange r;
    try {
      r = IntensityRangeOf(tr, s.rest_from, s.rest_to);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(s.file + ": " + what + ": " + e.what());
    }
    if (o.range_top == RangeTop::kStrongestHold) {
      double top = -std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < tr.size(); ++i) {
        const GripTrial& t = s.trials[from[i]];
        std::vector<double> plateau;
        for (Eigen::Index w = 0; w < tr[i].rms.size(); ++w) {
          const double mid = 0.5 * (tr[i].start[w] + tr[i].end[w]);
          if (mid >= t.cue + o.plateau_delay && mid <= t.cue + t.hold) plateau.push_back(tr[i].rms[w]);
        }
        if (!plateau.empty()) top = std::max(top, Median(plateau));
      }
      if (!std::isfinite(top)) throw std::invalid_argument(s.file + ": " + what + ": no trial has RMS windows in its hold's plateau");
      r.max = top;
      if (!(r.max > r.min)) throw std::invalid_argument(s.file + ": " + what + ": the strongest hold is no louder than the rest (flat signal?)");
    }
    return r;
  };
  if (traces[0].empty()) throw std::invalid_argument(s.file + ": no trial can be used (each is listed with its reason in the report)");
  cal.fdp = range(traces[0], owner[0], s.fdp_channel);
  cal.force = range(force_traces, owner[0], "grip force");
  if (traces[1].empty()) {
    cal.edc = {kNaN, kNaN};
    cal.warnings.push_back("no trial has a usable " + s.edc_channel + " channel");
  } else {
    cal.edc = range(traces[1], owner[1], s.edc_channel);
  }
  // 4. Per trial: the normalised pairs in the squeeze (cue to the end of the hold), the peaks,
  //    and whether the grip reached the instructed level.
  for (size_t k = 0; k < nt; ++k) {
    GripTrialResult& r = cal.trials[k];
    if (!r.problem.empty()) continue;
    const GripTrial& t = s.trials[k];
    const Windows& w = windows[k];
    const RmsTrace& tr = w.channel[0];
    double peak_n = -std::numeric_limits<double>::infinity(), pf = peak_n, pe = peak_n, pd = peak_n;
    std::vector<GripSample> pairs;
    for (Eigen::Index i = 0; i < tr.rms.size(); ++i) {
      const double mid = 0.5 * (tr.start[i] + tr.end[i]);
      if (mid < t.cue || mid > t.cue + t.hold) continue;
      const double e = cal.fdp.Normalise(tr.rms[i]), f = cal.force.Normalise(w.force[i]);
      pairs.push_back({static_cast<int>(k), e, f});
      pd = std::max(pd, e);
      pf = std::max(pf, f);
      peak_n = std::max(peak_n, w.force[i]);
      if (edc_ok[k]) pe = std::max(pe, cal.edc.Normalise(w.channel[1].rms[i]));
    }
    if (pairs.empty()) {
      r.problem = "no RMS window between the cue (" + Fmt(t.cue) + " s) and the end of the hold (" + Fmt(t.cue + t.hold) + " s)";
      continue;
    }
    r.peak_fdp = pd;
    r.peak_edc = edc_ok[k] ? pe : kNaN;
    r.peak_force = pf;
    r.peak_force_newton = peak_n;
    r.samples = static_cast<int>(pairs.size());
    const double wanted = t.level * cal.force.max;
    if (peak_n < o.weak_fraction * wanted) {
      r.problem = "the grip peaked at " + Fmt(peak_n) + " N, under " + Fmt(100 * o.weak_fraction) + " % of the instructed " +
                  Fmt(100 * t.level) + " % of the session's largest grip (" + Fmt(cal.force.max) + " N)";
      continue;
    }
    r.used = true;
    auto& dest = t.kind == GripTrialKind::kIsometric ? cal.isometric : cal.exercise;
    dest.insert(dest.end(), pairs.begin(), pairs.end());
  }
  // 5. The grip model on the isometric trials, outlier trials left out one at a time (§5.4.2),
  //    and its error on the exercise trials.
  if (cal.isometric.empty()) throw std::invalid_argument(s.file + ": no usable isometric trial to fit the grip model on");
  try {
    cal.fit = FitGripModel(cal.isometric, o.fit);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(s.file + ": " + e.what());
  }
  std::sort(cal.fit.outliers.begin(), cal.fit.outliers.end());
  for (int k : cal.fit.outliers) cal.trials[static_cast<size_t>(k)].outlier = true;
  for (const ParticipantError& e : cal.fit.participants) cal.trials[static_cast<size_t>(e.participant)].rmse = e.rmse;
  cal.validation_rmse = cal.validation_sd = kNaN;
  if (!cal.exercise.empty()) {
    const std::vector<ParticipantError> errors = GripErrors(cal.fit.model, cal.exercise);
    double mean = 0, ss = 0;
    for (const auto& e : errors) {
      mean += e.rmse / static_cast<double>(errors.size());
      cal.trials[static_cast<size_t>(e.participant)].rmse = e.rmse;
    }
    for (const auto& e : errors) ss += (e.rmse - mean) * (e.rmse - mean);
    cal.validation_rmse = mean;
    cal.validation_sd = errors.size() > 1 ? std::sqrt(ss / static_cast<double>(errors.size() - 1)) : kNaN;
  } else {
    cal.warnings.push_back("no usable exercise trial: the grip model is not validated");
  }
  // 6. §5.4.1 and Table 5.4 on the trials' peaks.
  std::vector<const GripTrialResult*> all;
  for (const auto& r : cal.trials) all.push_back(&r);
  cal.peaks = PeakStatistics(all);
  if (cal.peaks.full_trials < 2) cal.warnings.push_back("fewer than 2 usable 100 % isometric trials: no FDP-vs-EDC ANOVA");
  if (cal.peaks.trials < 3) cal.warnings.push_back("fewer than 3 usable isometric trials: no correlation table");
  // 7. §5.5.1: each 100 % trial from 0.5 s after the cue to its end, in thirds; the peak
  //    frequency of the first third by FFT and by the Gaussian-smoothed Welch PSD.
  std::vector<int> full;
  for (size_t k = 0; k < nt; ++k) {
    const GripTrial& t = s.trials[k];
    GripTrialResult& r = cal.trials[k];
    if (t.level < 0.999 || cols[2 * k] < 0 || r.problem.rfind(s.fdp_channel + " is a flat line", 0) == 0) continue;
    const double fs = Rate(t.emg);
    const int first = std::clamp(static_cast<int>(std::ceil((t.cue + o.fatigue_offset) * fs)), 0, t.emg.num_frames());
    const int n = t.emg.num_frames() - first;
    if (n < o.fatigue_parts * o.welch.segment_length) {
      cal.warnings.push_back(t.name + ": too short after the cue for the fatigue analysis");
      continue;
    }
    const Split parts = SplitEvenly(n, o.fatigue_parts);
    for (int p = 0; p < o.fatigue_parts; ++p) {
      GripPartSpectrum spectrum;
      spectrum.trial = static_cast<int>(k);
      spectrum.part = p;
      for (int c = 0; c < 2; ++c) {
        const Eigen::VectorXd seg = t.emg.values.col(cols[2 * k + c]).segment(first + parts.start[p], parts.length[p]);
        const PowerSpectrum P = WelchPsd(seg, fs, o.welch);
        const Eigen::VectorXd smooth = WindowedGaussianSmooth(P.density, o.smooth_window);
        spectrum.frequency = P.frequency;
        (c == 0 ? spectrum.fdp : spectrum.edc) = smooth;
        if (p != 0) continue;
        const Eigen::VectorXd mag = RealDft((seg.array() - seg.mean()).matrix()).cwiseAbs();
        if (c == 1 && !edc_ok[k]) continue;  // a flat EDC has no spectrum to speak of
        r.fft_peak_hz[c] = PeakFrequency(RealDftFrequencies(static_cast<int>(seg.size()), fs), mag);
        r.welch_peak_hz[c] = PeakFrequency(P.frequency, smooth);
      }
      cal.spectra.push_back(std::move(spectrum));
    }
    full.push_back(static_cast<int>(k));
  }
  const size_t m = static_cast<size_t>(std::max(1, o.fatigue_trials));
  if (full.size() >= 2 * m) {
    cal.fatigue_first.assign(full.begin(), full.begin() + static_cast<long>(m));
    cal.fatigue_last.assign(full.end() - static_cast<long>(m), full.end());
    std::vector<const GripTrialResult*> first, last;
    for (int k : cal.fatigue_first) first.push_back(&cal.trials[static_cast<size_t>(k)]);
    for (int k : cal.fatigue_last) last.push_back(&cal.trials[static_cast<size_t>(k)]);
    cal.fatigue = FatigueTest(first, last);
  } else {
    cal.fatigue = FatigueTest({}, {});
    cal.warnings.push_back("fewer than " + std::to_string(2 * m) + " 100 % trials: no fatigue ANOVA");
  }
  return cal;
}

}  // namespace msk
