// The grip-strength study's tools end to end (thesis chapter 5): phri-sim grip-session makes a
// calibration session with known truth, msk-emg session calibrates it, msk-emg cohort pools
// participants, msk-trial uses the calibration. Bad sessions fail per trial, cleanly.

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {

nlohmann::json ReadJson(const std::string& path) { return nlohmann::json::parse(test::ReadText(path)); }

}  // namespace

TEST_CASE("msk-emg session: a generated session's planted outlier trials are the ones flagged, and grip_model.json carries the ranges") {
  const std::string dir = test::ScratchDir("grip_session_tool");
  auto r = test::RunTool("phri-sim", "grip-session --participant P07 --seed 7 --outliers 2 -o " + dir + "/session");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json manifest = ReadJson(dir + "/session/session.json");
  REQUIRE(manifest.at("trials").size() == 18);
  int isometric = 0;
  for (const auto& t : manifest.at("trials")) {
    isometric += t.at("kind") == "isometric";
    CHECK(test::FileExists(dir + "/session/" + t.at("emg").get<std::string>()));
  }
  CHECK(isometric == 12);
  r = test::RunTool("msk-emg", "session --manifest " + dir + "/session/session.json -o " + dir + "/calibration");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json truth = ReadJson(dir + "/session/truth.json"), model = ReadJson(dir + "/calibration/grip_model.json");
  CHECK(model.at("fit").at("outlier_trials") == truth.at("outlier_trials"));
  CHECK(model.at("participant") == "P07");
  CHECK(model.at("normalisation").at("fdp").at("max").get<double>() > model.at("normalisation").at("fdp").at("min").get<double>());
  // The knee within 0.05 of the participant's true one (the top of the range is the strongest hold).
  CHECK(model.at("knee_activation").get<double>() == Approx(truth.at("participant").at("knee_activation").get<double>()).margin(0.05));
  for (const char* f : {"trials.csv", "samples.csv", "fatigue.csv", "spectra.csv", "statistics.csv", "report.md"}) CHECK(test::FileExists(dir + "/calibration/" + f));
  const std::string report = test::ReadText(dir + "/calibration/report.md");
  CHECK_THAT(report, Catch::Contains("thesis, cohort: μ = 0.2035") && Catch::Contains("F(1, 2)"));
  // apply-grip reads the same file as a grip model.
  r = test::RunTool("msk-emg", "apply-grip --model " + dir + "/calibration/grip_model.json --force " + dir + "/session/isometric03_grip.sto --force-range 0 " +
                                   std::to_string(model.at("normalisation").at("force_N").at("max").get<double>()) + " -o " + dir + "/activation.sto");
  INFO(r.err);
  CHECK(r.exit_code == 0);
}

TEST_CASE("msk-emg session: a missing trial file is reported with the trial's name, exit 1, and the rest is calibrated, and a broken manifest writes nothing") {
  const std::string dir = test::ScratchDir("grip_session_tool_faults");
  auto r = test::RunTool("phri-sim", "grip-session --seed 2 -o " + dir + "/session");
  REQUIRE(r.exit_code == 0);
  std::filesystem::remove(dir + "/session/isometric05_emg.sto");
  r = test::RunTool("msk-emg", "session --manifest " + dir + "/session/session.json -o " + dir + "/calibration");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("isometric05: ") && Catch::Contains("isometric05_emg.sto: no such file"));
  const nlohmann::json model = ReadJson(dir + "/calibration/grip_model.json");
  int used = 0;
  for (const auto& t : model.at("trials")) used += t.at("used").get<bool>();
  CHECK(used == 17);
  CHECK_THAT(test::ReadText(dir + "/calibration/report.md"), Catch::Contains("| isometric05 | isometric | 66 % | no |"));
  // A manifest whose trial has no level: exit 2, the key named, no output folder.
  std::string text = test::ReadText(dir + "/session/session.json");
  text.replace(text.find("\"level\""), 7, "\"levels\"");
  test::WriteText(dir + "/session/broken.json", text);
  r = test::RunTool("msk-emg", "session --manifest " + dir + "/session/broken.json -o " + dir + "/broken");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("broken.json") && Catch::Contains("trials[0].level"));
  CHECK_FALSE(test::FileExists(dir + "/broken/grip_model.json"));
}

TEST_CASE("msk-emg cohort: three participants pooled, the fatigue ANOVA over their first and last two 100 % trials") {
  const std::string dir = test::ScratchDir("grip_cohort_tool");
  std::string sessions;
  for (int p = 1; p <= 3; ++p) {
    const std::string id = "P" + std::to_string(p);
    auto r = test::RunTool("phri-sim", "grip-session --participant " + id + " --seed " + std::to_string(10 + p) + " -o " + dir + "/" + id);
    REQUIRE(r.exit_code == 0);
    r = test::RunTool("msk-emg", "session --manifest " + dir + "/" + id + "/session.json -o " + dir + "/" + id + "_calibration");
    REQUIRE(r.exit_code == 0);
    sessions += " " + dir + "/" + id + "_calibration";
  }
  auto r = test::RunTool("msk-emg", "cohort --sessions" + sessions + " -o " + dir + "/cohort");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json cohort = ReadJson(dir + "/cohort/cohort.json");
  CHECK(cohort.at("participants") == nlohmann::json({"P1", "P2", "P3"}));
  CHECK(cohort.at("fit").at("outlier_participants").empty());
  const std::string report = test::ReadText(dir + "/cohort/cohort_report.md");
  CHECK_THAT(report, Catch::Contains("6 against 6 trials") && Catch::Contains("F(1, 10)"));
  // A folder that is not a calibration: named, exit 2.
  r = test::RunTool("msk-emg", "cohort --sessions" + sessions + " " + dir + " -o " + dir + "/cohort2");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("grip_model.json"));
}

TEST_CASE("phri-sim: the trial's flags are required without a subcommand, and msk-trial without a calibration holds nothing") {
  const std::string dir = test::ScratchDir("grip_session_tool_flags");
  auto r = test::RunTool("phri-sim", "--robot " + test::ProjectPath("models/sawyer/sawyer.urdf") + " -o " + dir + "/t");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--model is required"));
  r = test::RunTool("phri-sim", "grip-session --seed 1 --cue 5 --hold 5 --duration 9 -o " + dir + "/s");
  CHECK(r.exit_code == 2);
  CHECK_FALSE(test::FileExists(dir + "/s/session.json"));
  r = test::RunTool("phri-sim", "--model " + test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim") + " --robot " + test::ProjectPath("models/sawyer/sawyer.urdf") +
                                    " --handle " + test::ProjectPath("models/sawyer/handle.json") + " -o " + dir + "/trial");
  REQUIRE(r.exit_code == 0);
  r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/trial.json -o " + dir + "/out");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string report = test::ReadText(dir + "/out/report.md");
  CHECK_THAT(report, Catch::Contains("No grip calibration") && Catch::Contains("nothing held"));
  CHECK_THAT(report, !Catch::Contains("FDP/EDC activation within"));
}
