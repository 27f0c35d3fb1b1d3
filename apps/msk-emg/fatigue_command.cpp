// msk-emg fatigue: Welch PSD per part of each trial (thirds by default), smoothed, the plain
// FFT magnitude spectrum of the whole trial and each part, their mean and peak frequencies, and
// a one-way ANOVA of the mean frequencies of the first against the last trial.

#include <filesystem>
#include <sstream>

#include "commands.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/fft.hpp"
#include "msk/emg/spectrum.hpp"
#include "msk/emg/statistics.hpp"
#include "msk/io/atomic_file.hpp"
#include "recording.hpp"

namespace msk_emg {

std::string RunFatigue(const Inputs& in) {
  std::filesystem::create_directories(in.output);
  msk::StagedOutputs out;
  std::vector<Recording> recs;
  for (const std::string& f : in.emg) recs.push_back(ReadRecording(f, in.channels));
  const size_t nc = recs.front().channels.size();
  msk::WelchSettings ws;
  ws.segment_length = in.segment;
  ws.overlap = in.overlap;
  std::vector<std::vector<double>> welch_rows, fft_rows;
  std::vector<std::vector<Eigen::VectorXd>> mean_freq(recs.size(), std::vector<Eigen::VectorXd>(nc));  // [trial][channel] per part
  for (size_t k = 0; k < recs.size(); ++k) {
    const Recording& r = recs[k];
    if (r.channels != recs.front().channels) throw msk::ParseError(r.file, "has other channels than " + recs.front().file);
    const int n = static_cast<int>(r.time.size());
    const msk::Split parts = msk::SplitEvenly(n, in.parts);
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
        msk::PowerSpectrum P;
        try {
          P = msk::WelchPsd(seg, r.fs, ws);
        } catch (const std::invalid_argument& e) {
          throw msk::ParseError(r.file, std::string("part ") + std::to_string(p + 1) + ": " + e.what());
        }
        const Eigen::VectorXd G = msk::GaussianSmooth(P.density, in.smooth_sigma), M = msk::WindowedGaussianSmooth(P.density, in.smooth_window);
        for (auto* v : {&psd, &gauss, &ml}) {
          (*v)[0].segment(p * bins, bins).setConstant(p + 1);
          (*v)[1].segment(p * bins, bins) = Eigen::VectorXd::LinSpaced(bins, 0, bins - 1);
          (*v)[2].segment(p * bins, bins) = P.frequency;
        }
        psd[3 + c].segment(p * bins, bins) = P.density;
        gauss[3 + c].segment(p * bins, bins) = G;
        ml[3 + c].segment(p * bins, bins) = M;
        mean_freq[k][c][p] = msk::MeanFrequency(P.frequency, P.density);
        welch_rows.push_back({double(k + 1), double(p + 1), double(c), double(parts.start[p]), double(parts.start[p] + parts.length[p]),
                              double(parts.length[p]), double(P.segments), msk::MeanFrequency(P.frequency, P.density),
                              msk::PeakFrequency(P.frequency, P.density), msk::MeanFrequency(P.frequency, G),
                              msk::PeakFrequency(P.frequency, G), msk::MeanFrequency(P.frequency, M), msk::PeakFrequency(P.frequency, M)});
      }
    }
    std::vector<std::string> labels{"third", "bin", "freq_hz"};
    for (const auto& ch : r.channels) labels.push_back(ch);
    out.Stage(OutputPath(in.output, r.stem, "_welch_psd.csv"), [&, t = Columns(labels, psd)](std::ostream& o) { msk::WriteCsv(o, t); });
    out.Stage(OutputPath(in.output, r.stem, "_welch_psd_gauss.csv"), [&, t = Columns(labels, gauss)](std::ostream& o) { msk::WriteCsv(o, t); });
    out.Stage(OutputPath(in.output, r.stem, "_welch_psd_gauss_matlablike.csv"),
              [&, t = Columns(labels, ml)](std::ostream& o) { msk::WriteCsv(o, t); });
    // FFT magnitude of the whole trial (segment 0) and of each part.
    std::vector<std::vector<double>> mag_rows;
    for (int s = 0; s <= in.parts; ++s) {
      const int start = s == 0 ? 0 : parts.start[s - 1], len = s == 0 ? n : parts.length[s - 1];
      const Eigen::VectorXd f = msk::RealDftFrequencies(len, r.fs);
      std::vector<Eigen::VectorXd> mags;
      for (size_t c = 0; c < nc; ++c) {
        const Eigen::VectorXd seg = r.values.col(static_cast<Eigen::Index>(c)).segment(start, len);
        const Eigen::VectorXd S = msk::RealDft(seg).cwiseAbs(), D = msk::RealDft((seg.array() - seg.mean()).matrix()).cwiseAbs();
        mags.push_back(S);
        fft_rows.push_back({double(k + 1), double(s), double(c), double(start), double(start + len), double(len), msk::MeanFrequency(f, S),
                            msk::PeakFrequency(f, S), msk::MeanFrequency(f, D), msk::PeakFrequency(f, D)});
      }
      for (Eigen::Index b = 0; b < f.size(); ++b) {
        std::vector<double> row{double(s), double(b), f[b]};
        for (const auto& m : mags) row.push_back(m[b]);
        mag_rows.push_back(row);
      }
    }
    std::vector<std::string> mag_labels{"segment", "bin", "freq_hz"};
    for (const auto& ch : r.channels) mag_labels.push_back(ch);
    const msk::CsvTable mag = msk::CsvTableFromRows(mag_labels, mag_rows);
    out.Stage(OutputPath(in.output, r.stem, "_fft_magnitude.csv"), [t = mag](std::ostream& o) { msk::WriteCsv(o, t); });
  }
  auto table = msk::CsvTableFromRows;
  const msk::CsvTable welch = table({"trial", "third", "channel_index", "start_sample", "stop_sample_exclusive", "n_samples",
                                     "n_welch_segments", "welch_mean_freq_hz", "welch_peak_freq_hz", "gauss_mean_freq_hz",
                                     "gauss_peak_freq_hz", "gauss_matlablike_mean_freq_hz", "gauss_matlablike_peak_freq_hz"},
                                    welch_rows);
  const msk::CsvTable fft = table({"trial", "segment", "channel_index", "start_sample", "stop_sample_exclusive", "n_samples",
                                   "fft_mag_mean_freq_hz", "fft_mag_peak_freq_hz", "fft_mag_demeaned_mean_freq_hz",
                                   "fft_mag_demeaned_peak_freq_hz"},
                                  fft_rows);
  out.Stage((std::filesystem::path(in.output) / "welch_features.csv").string(), [&](std::ostream& o) { msk::WriteCsv(o, welch); });
  out.Stage((std::filesystem::path(in.output) / "fft_features.csv").string(), [&](std::ostream& o) { msk::WriteCsv(o, fft); });
  std::string report;
  if (recs.size() >= 2) {  // mean frequency of the first trial's parts against the last trial's
    std::vector<std::vector<double>> rows;
    for (size_t c = 0; c < nc; ++c) {
      const msk::Anova a = msk::OneWayAnova({mean_freq.front()[c], mean_freq.back()[c]});
      rows.push_back({double(c), mean_freq.front()[c].mean(), mean_freq.back()[c].mean(), a.F, a.p, double(a.df_between), double(a.df_within)});
      std::ostringstream s;
      s << "; " << recs.front().channels[c] << " mean frequency " << mean_freq.front()[c].mean() << " -> " << mean_freq.back()[c].mean()
        << " Hz, F(" << a.df_between << "," << a.df_within << ") = " << a.F << ", p = " << a.p;
      report += s.str();
    }
    const msk::CsvTable anova = table({"channel_index", "first_mean_freq_hz", "last_mean_freq_hz", "F", "p", "df_between", "df_within"}, rows);
    out.Stage((std::filesystem::path(in.output) / "fatigue_anova.csv").string(), [&](std::ostream& o) { msk::WriteCsv(o, anova); });
  }
  out.Commit();
  return std::to_string(recs.size()) + " trial(s): " + std::to_string(out.paths().size()) + " files in " + in.output + report;
}

}  // namespace msk_emg
