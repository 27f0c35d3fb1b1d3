// msk-emg recomputes every case of tests/reference/scipy-emg from the command line, in the
// reference's own CSV layouts; and fits/applies the grip model; and rejects bad input.

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "msk/emg/grip_model.hpp"
#include "msk/io/csv_file.hpp"
#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

namespace {

std::string Ref(const std::string& name) { return test::ReferencePath("reference/scipy-emg/" + name); }

// Worst difference over the reference's columns, scaled per column by `scale(column)`.
double Compare(const std::string& ours_path, const std::string& ref_path, bool relative_to_max) {
  const msk::CsvTable ours = msk::ReadCsv(ours_path, msk::CsvMissing::kAllowed), ref = msk::ReadCsv(ref_path, msk::CsvMissing::kAllowed);
  REQUIRE(ours.values.rows() == ref.values.rows());
  double worst = 0;
  for (size_t c = 0; c < ref.labels.size(); ++c) {
    const int oc = ours.FindColumn(ref.labels[c]);
    INFO(ours_path << " lacks column " << ref.labels[c]);
    REQUIRE(oc >= 0);
    const Eigen::VectorXd a = ours.values.col(oc), b = ref.values.col(static_cast<Eigen::Index>(c));
    if (relative_to_max) {
      const double range = std::max(b.maxCoeff() - b.minCoeff(), b.cwiseAbs().maxCoeff());
      worst = test::Worst(worst, (a - b).cwiseAbs().maxCoeff() / (range > 0 ? range : 1));
    } else {
      worst = test::Worst(worst, ((a - b).array().abs() / b.array().abs().max(1e-300)).maxCoeff());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("msk-emg: butter, process and fatigue reproduce every SciPy reference file") {
  const std::string dir = test::ScratchDir("msk_emg_ref");
  auto r = test::RunTool("msk-emg", "butter --order 4 --band low --cutoff 4 --fs 1000 -o " + dir + "/butter.csv");
  REQUIRE(r.exit_code == 0);
  CHECK(Compare(dir + "/butter.csv", Ref("butter_lowpass_4hz_coefficients.csv"), false) < 1e-9);
  const std::string trials = Ref("signal_trial1.csv") + " " + Ref("signal_trial2.csv") + " " + Ref("signal_trial3.csv");
  r = test::RunTool("msk-emg", "process --emg " + trials + " -o " + dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  r = test::RunTool("msk-emg", "fatigue --emg " + trials + " -o " + dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  double rect = 0, env = 0, rms = 0, psd = 0, mag = 0;
  for (int k = 1; k <= 3; ++k) {
    const std::string ours = dir + "/signal_trial" + std::to_string(k), n = std::to_string(k);
    rect = test::Worst(rect, Compare(ours + "_rectified.csv", Ref("rectified_trial" + n + ".csv"), false));
    env = test::Worst(env, Compare(ours + "_envelope.csv", Ref("envelope_trial" + n + ".csv"), true));
    env = test::Worst(env, Compare(ours + "_envelope_trimmed.csv", Ref("envelope_trimmed_trial" + n + ".csv"), true));
    rms = test::Worst(rms, Compare(ours + "_rms.csv", Ref("rms_trial" + n + ".csv"), false));
    for (const char* kind : {"welch_psd", "welch_psd_gauss", "welch_psd_gauss_matlablike"})
      psd = test::Worst(psd, Compare(ours + "_" + kind + ".csv", Ref(std::string(kind) + "_trial" + n + ".csv"), true));
    mag = test::Worst(mag, Compare(ours + "_fft_magnitude.csv", Ref("fft_magnitude_trial" + n + ".csv"), true));
  }
  const double welch = Compare(dir + "/welch_features.csv", Ref("welch_features.csv"), false);
  const double fft = Compare(dir + "/fft_features.csv", Ref("fft_features.csv"), false);
  INFO("rectified " << rect << ", envelope " << env << " of range, RMS " << rms << ", PSD " << psd << " of max, FFT " << mag
                    << " of max, Welch features " << welch << ", FFT features " << fft << " (relative)");
  CHECK(rect < 1e-12);
  CHECK(env < 1e-9);
  CHECK(rms < 1e-12);
  CHECK(psd < 1e-9);
  CHECK(mag < 1e-9);
  CHECK(welch < 1e-9);
  CHECK(fft < 1e-9);
  // Normalisation ranges and normalised RMS are there too.
  const msk::CsvTable ranges = msk::ReadCsv(dir + "/normalisation_ranges.csv", msk::CsvMissing::kAllowed);
  CHECK(ranges.values.rows() == 3);
  const msk::CsvTable norm = msk::ReadCsv(dir + "/signal_trial3_rms_normalised.csv", msk::CsvMissing::kAllowed);
  CHECK(norm.values.col(norm.GetColumn("FDP")).maxCoeff() == Approx(1.0));  // the 100 % trial holds the maximum
}

TEST_CASE("msk-emg stats: ANOVA and correlations equal SciPy's table") {
  const std::string dir = test::ScratchDir("msk_emg_stats");
  const auto r = test::RunTool("msk-emg", "stats --input " + Ref("stats_inputs.csv") +
                                              " --anova group1,group2 --correlate x:y,x_ties:y_ties,group1:group2 -o " + dir + "/stats.csv");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  auto read = [](const std::string& path) {
    std::ifstream f(path);
    std::string line;
    std::getline(f, line);
    std::map<std::string, double> m;
    while (std::getline(f, line)) {
      const auto q2 = line.rfind(',');
      m[line.substr(0, q2)] = std::stod(line.substr(q2 + 1));
    }
    return m;
  };
  const auto ours = read(dir + "/stats.csv"), ref = read(Ref("stats_results.csv"));
  REQUIRE(ours.size() == ref.size());
  double worst = 0;
  for (const auto& [key, value] : ref) {
    INFO(key);
    REQUIRE(ours.count(key) == 1);
    worst = test::Worst(worst, std::abs(ours.at(key) - value) / std::abs(value));
  }
  INFO("worst relative difference " << worst);
  CHECK(worst < 1e-9);
}

TEST_CASE("msk-emg fit-grip and apply-grip: synthetic participants, a planted outlier, and the inverse map") {
  const std::string dir = test::ScratchDir("msk_emg_grip");
  msk::GripModel truth;
  truth.knee_activation = 0.42;
  truth.slope_low = 0.3 / 0.42;
  truth.slope_high = 0.7 / 0.58;
  std::mt19937 rng(2024);
  std::normal_distribution<double> g(0.0, 1.0);
  std::ofstream f(dir + "/samples.csv");
  f << "participant,kind,activation,force\n";
  for (int kind : {0, 1})
    for (int p = 1; p <= 10; ++p)
      for (double level : {1.0 / 3, 2.0 / 3, 1.0})
        for (int k = 0; k < 60; ++k) {
          const double hold = truth.Activation(level);
          const double e = k < 20 ? hold * (k + 0.5) / 20 : std::clamp(hold + 0.05 * g(rng), 0.0, 1.0);
          double force = truth.Force(e) + 0.03 * g(rng);
          if (p == 4 && kind == 0) force = 0.9 * (1 - force);  // participant 4's isometric data are wrong
          f << p << ',' << kind << ',' << e << ',' << force << '\n';
        }
  f.close();
  auto r = test::RunTool("msk-emg", "fit-grip --samples " + dir + "/samples.csv -o " + dir + "/grip.json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream jf(dir + "/grip.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  CHECK(j["knee_activation"].get<double>() == Approx(truth.knee_activation).epsilon(0.02));
  CHECK(j["slope_low"].get<double>() == Approx(truth.slope_low).epsilon(0.02));
  CHECK(j["slope_high"].get<double>() == Approx(truth.slope_high).epsilon(0.02));
  CHECK(j["fit"]["outliers"] == nlohmann::json::array({4}));
  CHECK(j["validation"]["mean_participant_rmse"].get<double>() == Approx(0.03).epsilon(0.15));
  // A grip force trace of 50..250 N on a participant whose range is 20..320 N.
  msk::Table force;
  force.name = "grip";
  force.labels = {"grip_force"};
  force.time = Eigen::VectorXd::LinSpaced(11, 0, 1);
  force.values = Eigen::VectorXd::LinSpaced(11, 50, 250);
  msk::WriteStorage(dir + "/grip.sto", force);
  r = test::RunTool("msk-emg", "apply-grip --model " + dir + "/grip.json --force " + dir + "/grip.sto --force-range 20 320 -o " + dir + "/act.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table act = msk::ReadStorage(dir + "/act.sto");
  REQUIRE(act.labels == std::vector<std::string>{"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"});
  msk::GripModel fitted;
  fitted.knee_activation = j["knee_activation"];
  fitted.slope_low = j["slope_low"];
  fitted.slope_high = j["slope_high"];
  for (int k = 0; k < act.num_frames(); ++k) {
    const double normalised = (force.values(k, 0) - 20) / 300;
    CHECK(fitted.Force(act.values(k, 0)) == Approx(normalised).margin(1e-12));  // the inverse map
    CHECK(act.values(k, 7) == act.values(k, 0));
  }
}

TEST_CASE("msk-emg: non-monotone time, a missing channel and a sampling rate too low give clear errors and no output") {
  const std::string dir = test::ScratchDir("msk_emg_bad");
  test::WriteText(dir + "/back.csv", "t,FDP\n0,1\n0.001,2\n0.0005,3\n0.002,4\n");
  auto r = test::RunTool("msk-emg", "process --emg " + dir + "/back.csv -o " + dir + "/out1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(dir + "/back.csv") && Catch::Contains("time must increase"));
  r = test::RunTool("msk-emg", "process --emg " + Ref("signal_trial1.csv") + " --channels FDP,ECU -o " + dir + "/out2");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("signal_trial1.csv") && Catch::Contains("no channel 'ECU'"));
  std::string slow = "t,FDP\n";
  for (int k = 0; k < 200; ++k) slow += std::to_string(k / 5.0) + "," + std::to_string(std::sin(k)) + "\n";
  test::WriteText(dir + "/slow.csv", slow);
  r = test::RunTool("msk-emg", "process --emg " + dir + "/slow.csv -o " + dir + "/out3");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("slow.csv") && Catch::Contains("sampling rate is too low"));
  for (const char* o : {"/out1", "/out2", "/out3"})
    CHECK_FALSE(test::FileExists(dir + o + "/normalisation_ranges.csv"));
  CHECK_FALSE(test::FileExists(dir + "/out3/slow_rectified.csv"));
}

TEST_CASE("msk-emg apply-grip: a grip model with a zero or non-finite slope is refused by name") {
  const std::string dir = test::ScratchDir("msk_emg_grip_bad");
  test::WriteText(dir + "/grip.sto", "grip\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tgrip_force\n0\t50\n1\t60\n");
  for (const std::string& bad : {std::string("\"slope_low\": 0"), std::string("\"slope_low\": 1e400")}) {
    test::WriteText(dir + "/grip.json", "{\"knee_force\": 0.3, \"knee_activation\": 0.5, " + bad + ", \"slope_high\": 1}");
    const auto r = test::RunTool("msk-emg", "apply-grip --model " + dir + "/grip.json --force " + dir + "/grip.sto --force-range 20 320 -o " + dir + "/act.sto");
    INFO(bad << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.signal == 0);
    CHECK_THAT(r.err, Catch::Contains("grip.json"));
    CHECK_FALSE(test::FileExists(dir + "/act.sto"));
  }
}
