// msk-emg fatigue (msk/tool/emg_tools.hpp): Welch PSD per part of each trial (thirds by
// default), smoothed, the plain FFT magnitude spectrum of the whole trial and each part, their
// mean and peak frequencies, and a one-way ANOVA of the mean frequencies of the first against
// the last trial.

#include <filesystem>
#include <sstream>

#include "msk/tool/emg_tools.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/fft.hpp"
#include "msk/emg/spectrum.hpp"
#include "msk/emg/statistics.hpp"
#include "msk/io/csv_file.hpp"
#include "msk/io/emg_recording_file.hpp"

namespace msk {

ToolRun RunEmgFatigue(const EmgFatigueOptions& in) {
  ToolRun run;
  auto stage = [&](const std::string& path, const CsvTable& t) {
    std::ostringstream o;
    WriteCsv(o, t);
    run.outputs.emplace_back(path, o.str());
  };
  std::vector<EmgRecording> recs;
  for (const std::string& f : in.emg) recs.push_back(ReadEmgRecording(f, in.channels));
  const size_t nc = recs.front().channels.size();
  WelchSettings ws;
  ws.segment_length = in.segment;
  ws.overlap = in.overlap;
  std::vector<std::vector<double>> welch_rows, fft_rows;
  std::vector<std::vector<Eigen::VectorXd>> mean_freq(recs.size(), std::vector<Eigen::VectorXd>(nc));  // [trial][channel] per part
  for (size_t k = 0; k < recs.size(); ++k) {
    const EmgRecording& r = recs[k];
    if (r.channels != recs.front().channels) throw ParseError(r.file, "has other channels than " + recs.front().file);
    const int n = static_cast<int>(r.time.size());
    const Split parts = SplitEvenly(n, in.parts);
    const int bins = in.segment / 2 + 1;
    std::vector<Eigen::VectorXd> psd(3 + nc), gauss(3 + nc), ml(3 + nc);
    for (auto* v : {&psd, &gauss, &ml}) {
      (*v)[0].resize(in.parts * bins);
      (*v)[1].resize(in.parts * bins);
      (*v)[2].resize(in.parts * bins);
      for (size_t c = 0; c < nc; ++c) (*v)[3 + c].resize(in.parts * bins);
    }
    for (size_t c = 0; c < nc; ++c) mean_freq[k][c].resize(in.parts);
    for (int p = 0; p < in.parts; ++p) {
      for (size_t c = 0; c < nc; ++c) {
        const Eigen::VectorXd seg = r.values.col(static_cast<Eigen::Index>(c)).segment(parts.start[p], parts.length[p]);
        PowerSpectrum P;
        try {
          P = WelchPsd(seg, r.fs, ws);
        } catch (const std::invalid_argument& e) {
          throw ParseError(r.file, std::string("part ") + std::to_string(p + 1) + ": " + e.what());
        }
        const Eigen::VectorXd G = GaussianSmooth(P.density, in.smooth_sigma), M = WindowedGaussianSmooth(P.density, in.smooth_window);
        for (auto* v : {&psd, &gauss, &ml}) {
          (*v)[0].segment(p * bins, bins).setConstant(p + 1);
          (*v)[1].segment(p * bins, bins) = Eigen::VectorXd::LinSpaced(bins, 0, bins - 1);
          (*v)[2].segment(p * bins, bins) = P.frequency;
        }
        psd[3 + c].segment(p * bins, bins) = P.density;
        gauss[3 + c].segment(p * bins, bins) = G;
        ml[3 + c].segment(p * bins, bins) = M;
        mean_freq[k][c][p] = MeanFrequency(P.frequency, P.density);
        welch_rows.push_back({double(k + 1), double(p + 1), double(c), double(parts.start[p]), double(parts.start[p] + parts.length[p]),
                              double(parts.length[p]), double(P.segments), MeanFrequency(P.frequency, P.density),
                              PeakFrequency(P.frequency, P.density), MeanFrequency(P.frequency, G),
                              PeakFrequency(P.frequency, G), MeanFrequency(P.frequency, M), PeakFrequency(P.frequency, M)});
      }
    }
    std::vector<std::string> labels{"third", "bin", "freq_hz"};
    for (const auto& ch : r.channels) labels.push_back(ch);
    stage(StemPath(in.output, r.stem, "_welch_psd.csv"), CsvColumns(labels, psd));
    stage(StemPath(in.output, r.stem, "_welch_psd_gauss.csv"), CsvColumns(labels, gauss));
    stage(StemPath(in.output, r.stem, "_welch_psd_gauss_matlablike.csv"), CsvColumns(labels, ml));
    // FFT magnitude of the whole trial (segment 0) and of each part.
    std::vector<std::vector<double>> mag_rows;
    for (int s = 0; s <= in.parts; ++s) {
      const int start = s == 0 ? 0 : parts.start[s - 1], len = s == 0 ? n : parts.length[s - 1];
      const Eigen::VectorXd f = RealDftFrequencies(len, r.fs);
      std::vector<Eigen::VectorXd> mags;
      for (size_t c = 0; c < nc; ++c) {
        const Eigen::VectorXd seg = r.values.col(static_cast<Eigen::Index>(c)).segment(start, len);
        const Eigen::VectorXd S = RealDft(seg).cwiseAbs(), D = RealDft((seg.array() - seg.mean()).matrix()).cwiseAbs();
        mags.push_back(S);
        fft_rows.push_back({double(k + 1), double(s), double(c), double(start), double(start + len), double(len), MeanFrequency(f, S),
                            PeakFrequency(f, S), MeanFrequency(f, D), PeakFrequency(f, D)});
      }
      for (Eigen::Index b = 0; b < f.size(); ++b) {
        std::vector<double> row{double(s), double(b), f[b]};
        for (const auto& m : mags) row.push_back(m[b]);
        mag_rows.push_back(row);
      }
    }
    std::vector<std::string> mag_labels{"segment", "bin", "freq_hz"};
    for (const auto& ch : r.channels) mag_labels.push_back(ch);
    const CsvTable mag = CsvTableFromRows(mag_labels, mag_rows);
    stage(StemPath(in.output, r.stem, "_fft_magnitude.csv"), mag);
  }
  auto table = CsvTableFromRows;
  const CsvTable welch = table({"trial", "third", "channel_index", "start_sample", "stop_sample_exclusive", "n_samples",
                                     "n_welch_segments", "welch_mean_freq_hz", "welch_peak_freq_hz", "gauss_mean_freq_hz",
                                     "gauss_peak_freq_hz", "gauss_matlablike_mean_freq_hz", "gauss_matlablike_peak_freq_hz"},
                                    welch_rows);
  const CsvTable fft = table({"trial", "segment", "channel_index", "start_sample", "stop_sample_exclusive", "n_samples",
                                   "fft_mag_mean_freq_hz", "fft_mag_peak_freq_hz", "fft_mag_demeaned_mean_freq_hz",
                                   "fft_mag_demeaned_peak_freq_hz"},
                                  fft_rows);
  stage((std::filesystem::path(in.output) / "welch_features.csv").string(), welch);
  stage((std::filesystem::path(in.output) / "fft_features.csv").string(), fft);
  std::string report;
  if (recs.size() >= 2) {  // mean frequency of the first trial's parts against the last trial's
    std::vector<std::vector<double>> rows;
    for (size_t c = 0; c < nc; ++c) {
      const Anova a = OneWayAnova({mean_freq.front()[c], mean_freq.back()[c]});
      rows.push_back({double(c), mean_freq.front()[c].mean(), mean_freq.back()[c].mean(), a.F, a.p, double(a.df_between), double(a.df_within)});
      std::ostringstream s;
      s << "; " << recs.front().channels[c] << " mean frequency " << mean_freq.front()[c].mean() << " -> " << mean_freq.back()[c].mean()
        << " Hz, F(" << a.df_between << "," << a.df_within << ") = " << a.F << ", p = " << a.p;
      report += s.str();
    }
    const CsvTable anova = table({"channel_index", "first_mean_freq_hz", "last_mean_freq_hz", "F", "p", "df_between", "df_within"}, rows);
    stage((std::filesystem::path(in.output) / "fatigue_anova.csv").string(), anova);
  }
  run.summary = std::to_string(recs.size()) + " trial(s): " + std::to_string(run.outputs.size()) + " files in " + in.output + report;
  return run;
}

}  // namespace msk
