// Every processing step against SciPy 1.17 on the synthetic sEMG of tests/reference/scipy-emg
// (its README gives the exact calls). Tolerances are the issue's: 1e-9 relative, filtered signals
// within 1e-9 of the signal's range, a PSD within 1e-9 of that spectrum's maximum.

#include <catch2/catch.hpp>
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "msk/emg/butterworth.hpp"
#include "msk/emg/envelope.hpp"
#include "msk/emg/fft.hpp"
#include "msk/emg/linear_filter.hpp"
#include "msk/emg/spectrum.hpp"
#include "msk/emg/statistics.hpp"
#include "msk/io/csv_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const char* kChannels[3] = {"FDP", "EDC", "BIC"};

msk::CsvTable Ref(const std::string& name) { return msk::ReadCsv(test::ReferencePath("reference/scipy-emg/" + name), msk::CsvMissing::kAllowed); }

Eigen::VectorXd Col(const msk::CsvTable& t, const std::string& name) {
  const int c = t.FindColumn(name);
  REQUIRE(c >= 0);
  return t.values.col(c);
}

Eigen::VectorXd Signal(int trial, int channel) { return Col(Ref("signal_trial" + std::to_string(trial) + ".csv"), kChannels[channel]); }

double MaxRelative(const Eigen::VectorXd& ours, const Eigen::VectorXd& ref) {
  REQUIRE(ours.size() == ref.size());
  return ((ours - ref).array().abs() / ref.array().abs().max(1e-300)).maxCoeff();
}
double MaxScaled(const Eigen::VectorXd& ours, const Eigen::VectorXd& ref, double scale) {
  REQUIRE(ours.size() == ref.size());
  return (ours - ref).cwiseAbs().maxCoeff() / scale;
}
double Range(const Eigen::VectorXd& x) { return x.maxCoeff() - x.minCoeff(); }

}  // namespace

TEST_CASE("emg vs SciPy: 4th-order 4 Hz Butterworth low-pass coefficients") {
  const msk::CsvTable ref = Ref("butter_lowpass_4hz_coefficients.csv");
  const msk::TransferFunction tf = msk::DesignButterworth(4, msk::FilterBand::kLowPass, 1000, 4);
  const double eb = MaxRelative(tf.b, Col(ref, "b")), ea = MaxRelative(tf.a, Col(ref, "a"));
  INFO("relative error b " << eb << ", a " << ea);
  CHECK(eb < 1e-9);
  CHECK(ea < 1e-9);
}

TEST_CASE("emg vs SciPy: rectification, filtfilt envelope (full and trimmed) and sliding RMS") {
  double e_rect = 0, e_env = 0, e_trim = 0, e_rms = 0;
  for (int trial = 1; trial <= 3; ++trial) {
    const std::string k = std::to_string(trial);
    const msk::CsvTable rect = Ref("rectified_trial" + k + ".csv"), env = Ref("envelope_trial" + k + ".csv");
    const msk::CsvTable trim = Ref("envelope_trimmed_trial" + k + ".csv"), rms = Ref("rms_trial" + k + ".csv");
    for (int c = 0; c < 3; ++c) {
      const Eigen::VectorXd x = Signal(trial, c);
      e_rect = test::Worst(e_rect, MaxRelative(msk::Rectify(x), Col(rect, kChannels[c])));
      const Eigen::VectorXd e = msk::LinearEnvelope(x, 1000);
      const Eigen::VectorXd e_ref = Col(env, kChannels[c]);
      e_env = test::Worst(e_env, MaxScaled(e, e_ref, Range(e_ref)));
      const msk::SampleRange r = msk::TrimEnds(static_cast<int>(x.size()), 1000, 0.5);
      CHECK(r.first == 500);
      CHECK(r.count == 7000);
      e_trim = test::Worst(e_trim, MaxScaled(e.segment(r.first, r.count), Col(trim, kChannels[c]), Range(e_ref)));
      const msk::RmsWindows w = msk::SlidingRms(x, 250, 50);
      REQUIRE(w.rms.size() == 156);
      CHECK(w.start[155] == 7750);
      e_rms = test::Worst(e_rms, MaxRelative(w.rms, Col(rms, std::string("rms_") + kChannels[c])));
    }
  }
  INFO("rectified " << e_rect << ", envelope " << e_env << " of range, trimmed " << e_trim << ", RMS " << e_rms);
  CHECK(e_rect < 1e-12);
  CHECK(e_env < 1e-9);
  CHECK(e_trim < 1e-9);
  CHECK(e_rms < 1e-12);
}

TEST_CASE("emg vs SciPy: Welch PSD per third, Gaussian smoothing, mean and peak frequencies") {
  const msk::CsvTable seg = Ref("segments.csv"), feat = Ref("welch_features.csv");
  const msk::Split thirds = msk::SplitEvenly(8000, 3);
  for (int p = 0; p < 3; ++p) {
    CHECK(thirds.start[p] == seg.values(p, seg.FindColumn("start_sample")));
    CHECK(thirds.length[p] == seg.values(p, seg.FindColumn("n_samples")));
  }
  double e_psd = 0, e_gauss = 0, e_ml = 0, e_mean = 0;
  int peak_mismatch = 0, rows = 0;
  for (int trial = 1; trial <= 3; ++trial) {
    const std::string k = std::to_string(trial);
    const msk::CsvTable psd = Ref("welch_psd_trial" + k + ".csv"), gauss = Ref("welch_psd_gauss_trial" + k + ".csv");
    const msk::CsvTable ml = Ref("welch_psd_gauss_matlablike_trial" + k + ".csv");
    for (int c = 0; c < 3; ++c) {
      const Eigen::VectorXd x = Signal(trial, c);
      for (int p = 0; p < 3; ++p) {
        const msk::PowerSpectrum P = msk::WelchPsd(x.segment(thirds.start[p], thirds.length[p]), 1000);
        CHECK(P.segments == 19);
        const Eigen::VectorXd ref = Col(psd, kChannels[c]).segment(129 * p, 129);
        CHECK(P.frequency[128] == 500);
        e_psd = test::Worst(e_psd, MaxScaled(P.density, ref, ref.maxCoeff()));
        const Eigen::VectorXd G = msk::GaussianSmooth(P.density, 8.0), M = msk::WindowedGaussianSmooth(P.density, 40);
        const Eigen::VectorXd gref = Col(gauss, kChannels[c]).segment(129 * p, 129), mref = Col(ml, kChannels[c]).segment(129 * p, 129);
        e_gauss = test::Worst(e_gauss, MaxScaled(G, gref, gref.maxCoeff()));
        e_ml = test::Worst(e_ml, MaxScaled(M, mref, mref.maxCoeff()));
        // The features row of (trial, third, channel).
        int row = -1;
        for (int r = 0; r < feat.values.rows(); ++r)
          if (feat.values(r, 0) == trial && feat.values(r, 1) == p + 1 && feat.values(r, 2) == c) row = r;
        REQUIRE(row >= 0);
        ++rows;
        auto f = [&](const char* name) { return feat.values(row, feat.FindColumn(name)); };
        e_mean = test::Worst({e_mean, std::abs(msk::MeanFrequency(P.frequency, P.density) - f("welch_mean_freq_hz")),
                           std::abs(msk::MeanFrequency(P.frequency, G) - f("gauss_mean_freq_hz")),
                           std::abs(msk::MeanFrequency(P.frequency, M) - f("gauss_matlablike_mean_freq_hz"))});
        peak_mismatch += msk::PeakFrequency(P.frequency, P.density) != f("welch_peak_freq_hz");
        peak_mismatch += msk::PeakFrequency(P.frequency, G) != f("gauss_peak_freq_hz");
        peak_mismatch += msk::PeakFrequency(P.frequency, M) != f("gauss_matlablike_peak_freq_hz");
      }
    }
  }
  INFO("PSD " << e_psd << " of max, Gaussian " << e_gauss << ", MATLAB-like " << e_ml << ", mean frequency " << e_mean << " Hz");
  CHECK(rows == 27);
  CHECK(e_psd < 1e-9);
  CHECK(e_gauss < 1e-9);
  CHECK(e_ml < 1e-9);
  CHECK(e_mean < 1e-9);
  CHECK(peak_mismatch == 0);
}

TEST_CASE("emg vs SciPy: FFT magnitude spectra and their features, whole trial and thirds") {
  const msk::CsvTable feat = Ref("fft_features.csv");
  double e_mag = 0, e_mean = 0;
  int peak_mismatch = 0;
  for (int trial = 1; trial <= 3; ++trial) {
    const msk::CsvTable mag = Ref("fft_magnitude_trial" + std::to_string(trial) + ".csv");
    for (int c = 0; c < 3; ++c) {
      const Eigen::VectorXd x = Signal(trial, c);
      for (int r = 0; r < feat.values.rows(); ++r) {
        if (feat.values(r, 0) != trial || feat.values(r, 2) != c) continue;
        const int segment = static_cast<int>(feat.values(r, 1));
        const int start = static_cast<int>(feat.values(r, feat.FindColumn("start_sample")));
        const int n = static_cast<int>(feat.values(r, feat.FindColumn("n_samples")));
        const Eigen::VectorXd s = x.segment(start, n);
        const Eigen::VectorXd S = msk::RealDft(s).cwiseAbs(), D = msk::RealDft((s.array() - s.mean()).matrix()).cwiseAbs();
        const Eigen::VectorXd f = msk::RealDftFrequencies(n, 1000);
        // This segment's rows of the magnitude file.
        std::vector<double> ref;
        for (int k = 0; k < mag.values.rows(); ++k)
          if (mag.values(k, 0) == segment) ref.push_back(mag.values(k, mag.FindColumn(kChannels[c])));
        REQUIRE(static_cast<Eigen::Index>(ref.size()) == S.size());
        const Eigen::Map<Eigen::VectorXd> R(ref.data(), static_cast<Eigen::Index>(ref.size()));
        e_mag = test::Worst(e_mag, MaxScaled(S, R, R.maxCoeff()));
        auto v = [&](const char* name) { return feat.values(r, feat.FindColumn(name)); };
        e_mean = test::Worst({e_mean, std::abs(msk::MeanFrequency(f, S) - v("fft_mag_mean_freq_hz")),
                           std::abs(msk::MeanFrequency(f, D) - v("fft_mag_demeaned_mean_freq_hz"))});
        peak_mismatch += std::abs(msk::PeakFrequency(f, S) - v("fft_mag_peak_freq_hz")) > 1e-12 * (1 + v("fft_mag_peak_freq_hz"));
        peak_mismatch += std::abs(msk::PeakFrequency(f, D) - v("fft_mag_demeaned_peak_freq_hz")) > 1e-12 * (1 + v("fft_mag_demeaned_peak_freq_hz"));
      }
    }
  }
  INFO("magnitude " << e_mag << " of max, mean frequency " << e_mean << " Hz");
  CHECK(e_mag < 1e-9);
  CHECK(e_mean < 1e-9);
  CHECK(peak_mismatch == 0);
}

TEST_CASE("emg vs SciPy: ANOVA, Pearson and Spearman with p-values, ties included") {
  const msk::CsvTable in = Ref("stats_inputs.csv");
  // stats_results.csv has text columns: "test",quantity,value.
  std::ifstream f(test::ReferencePath("reference/scipy-emg/stats_results.csv"));
  std::string line;
  std::getline(f, line);
  std::map<std::string, double> ref;
  while (std::getline(f, line)) {
    const auto q2 = line.rfind(','), q1 = line.rfind(',', q2 - 1);
    std::string test = line.substr(0, q1);
    test.erase(std::remove(test.begin(), test.end(), '"'), test.end());
    ref[test + "/" + line.substr(q1 + 1, q2 - q1 - 1)] = std::stod(line.substr(q2 + 1));
  }
  REQUIRE(ref.size() == 16);
  auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  const msk::Anova a = msk::OneWayAnova({Col(in, "group1"), Col(in, "group2")});
  double worst = std::max(rel(a.F, ref["f_oneway(group1,group2)/F"]), rel(a.p, ref["f_oneway(group1,group2)/p"]));
  CHECK(a.df_between == 1);
  CHECK(a.df_within == 54);
  for (const auto& [x, y] : std::vector<std::pair<std::string, std::string>>{{"x", "y"}, {"x_ties", "y_ties"}, {"group1", "group2"}}) {
    const msk::Correlation p = msk::Pearson(Col(in, x), Col(in, y)), s = msk::Spearman(Col(in, x), Col(in, y));
    const std::string args = "(" + x + "," + y + ")";
    worst = test::Worst({worst, rel(p.r, ref["pearsonr" + args + "/r"]), rel(p.p, ref["pearsonr" + args + "/p"]),
                      rel(s.r, ref["spearmanr" + args + "/rho"]), rel(s.p, ref["spearmanr" + args + "/p"])});
  }
  INFO("worst relative difference " << worst);
  CHECK(worst < 1e-10);
}
