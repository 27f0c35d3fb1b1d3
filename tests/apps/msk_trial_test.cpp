// The coupled trial end to end: phri-sim makes a trial with known truth, msk-trial analyses it.
// Without marker noise every stage must give the truth back; broken inputs must fail cleanly.

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <cmath>
#include <map>
#include <regex>

#include "msk/io/storage_file.hpp"

#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {

std::string SimArgs(const std::string& out, double noise) {
  return "--model " + test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim") + " --robot " + test::ProjectPath("models/sawyer/sawyer.urdf") +
         " --handle " + test::ProjectPath("models/sawyer/handle.json") + " --marker-noise " + std::to_string(noise) + " -o " + out;
}

// The number after `prefix` in the report.
double Number(const std::string& report, const std::string& prefix) {
  const size_t at = report.find(prefix);
  REQUIRE(at != std::string::npos);
  return std::stod(report.substr(at + prefix.size()));
}

// The participant's grip calibration session (phri-sim grip-session in dir/session, msk-emg
// session in dir/calibration): the phri-sim flag that generates the trial's sEMG for that
// participant and the msk-trial flag that calibrates it.
struct Participant {
  std::string sim_flag, trial_flag;
};
Participant Calibrate(const std::string& dir, int seed = 1) {
  auto r = test::RunTool("phri-sim", "grip-session --seed " + std::to_string(seed) + " -o " + dir + "/session");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  r = test::RunTool("msk-emg", "session --manifest " + dir + "/session/session.json -o " + dir + "/calibration");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return {" --participant " + dir + "/session/truth.json", " --grip-calibration " + dir + "/calibration/grip_model.json"};
}

// phri-sim with `sim_args` (its output in dir/trial) for a calibrated participant, then msk-trial
// on it (dir/out): the report.
std::string SimulateAndAnalyse(const std::string& dir, const std::string& sim_args) {
  const Participant p = Calibrate(dir);
  auto r = test::RunTool("phri-sim", sim_args + p.sim_flag);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/trial.json -o " + dir + "/out" + p.trial_flag);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return test::ReadText(dir + "/out/report.md");
}

// The demo trial's acceptance figures, read from its report.
void CheckAcceptance(const std::string& rep) {
  CHECK(Number(rep, "(the low-passed coordinates ID and SO use): worst ") <= 0.5);
  CHECK(Number(rep, "ID RMS error <= 2 % of each coordinate's range: worst ") <= 2.0);
  CHECK(Number(rep, "(active shoulder and elbow muscles): worst ") >= 0.95);
  CHECK(Number(rep, "hand load within 1e-6 N of the simulated one: ") <= 1e-6);
  CHECK(Number(rep, "FDP/EDC activation within 0.05 RMS of the truth: ") <= 0.05);
  CHECK(rep.find("FAIL") == std::string::npos);
}

}  // namespace

TEST_CASE("msk-trial: a noise-free simulated trial comes back exactly (IK, ID, SO), FDP/EDC from the grip force through the calibrated grip model") {
  const std::string dir = test::ScratchDir("msk_trial_exact");
  const Participant p = Calibrate(dir, 4);
  auto r = test::RunTool("phri-sim", SimArgs(dir + "/trial", 0) + p.sim_flag);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* f : {"trial.json", "markers.trc", "robot_joints.sto", "wrench.sto", "emg.sto", "grip.sto", "truth_coordinates.mot", "truth_id.sto",
                        "truth_activation.sto", "truth_hand_load_ExternalLoads.xml", "truth_hand_load.mot"})
    CHECK(test::FileExists(dir + "/trial/" + f));
  // The simulated hand sits within 0.05 mm of the grip point, so the exact round trip uses the
  // markers alone.
  r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/trial.json --lowpass -1 --no-handle-constraint --grip-source force -o " + dir + "/out" +
                                    p.trial_flag);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string rep = test::ReadText(dir + "/out/report.md");
  INFO(rep);
  CHECK(Number(rep, "(the low-passed coordinates ID and SO use): worst ") < 1e-3);
  CHECK(Number(rep, "ID RMS error <= 2 % of each coordinate's range: worst ") < 0.1);
  // FDP and EDC are held at the estimate, not at the truth, and they cross the elbow and the
  // wrist: the other muscles make up the difference (0.999 when they were held at the truth).
  CHECK(Number(rep, "(active shoulder and elbow muscles): worst ") >= 0.995);
  // The grip force (±1 N) through the model fitted on the participant's session: the fit's
  // error, not the sEMG's scatter (0.030 on this participant at 33 % grip).
  CHECK(Number(rep, "FDP/EDC activation within 0.05 RMS of the truth: ") < 0.05);
  CHECK(Number(rep, "correlation ") > 0.99);
  // The hand load from the readings, at the samples both clocks share.
  CHECK(Number(rep, "hand load within 1e-6 N of the simulated one: ") < 1e-6);
  for (const char* f : {"hand_load_ExternalLoads.xml", "hand_load.mot", "ik.mot", "id.sto", "StaticOptimization_activation.sto", "emg_envelopes.sto"})
    CHECK(test::FileExists(dir + "/out/" + f));
}

TEST_CASE("msk-trial: the demo trial (1 mm marker noise, thesis trial model) meets every acceptance figure") {
  // scripts/demo.sh's trial: 180 mm Fitts reach, 1 mm noise, seed 1, the thesis' trial model
  // (pro_sup and deviation locked, placeholder bodies at 1e-8), coordinates at 2 Hz.
  const std::string dir = test::ScratchDir("msk_trial_demo");
  const std::string rep = SimulateAndAnalyse(dir, SimArgs(dir + "/trial", 1e-3) + " --distance 0.18 --width 0.0375");
  INFO(rep);
  CHECK_THAT(rep, Catch::Contains("pro_sup locked at 0") && Catch::Contains("set to 1e-08"));
  CheckAcceptance(rep);
  // Residual analysis picks a cutoff per coordinate: lower for elv_angle (0.3° of noise on a
  // small motion) than for elbow_flexion (0.02° on the largest).
  auto r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/trial.json --lowpass auto -o " + dir + "/auto");
  REQUIRE(r.exit_code == 0);
  const std::string autorep = test::ReadText(dir + "/auto/report.md");
  INFO(autorep);
  // The IK table's third column (coordinate | RMS raw | cutoff | RMS low-passed).
  const auto cutoff = [&](const std::string& c) {
    const size_t at = autorep.find("| " + c + " | ");
    REQUIRE(at != std::string::npos);
    const size_t second = autorep.find(" | ", at + c.size() + 4);
    return std::stod(autorep.substr(second + 3));
  };
  CHECK(cutoff("elv_angle") < cutoff("elbow_flexion"));
  r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/trial.json --lowpass fast -o " + dir + "/bad");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--lowpass takes a number (Hz) or auto"));
}

TEST_CASE("phri-sim: a reach out of the arm's workspace is refused, naming the joint at its limit, and writes nothing") {
  const std::string dir = test::ScratchDir("phri_sim_reach");
  // 240 mm toward the person: the elbow reaches its 130° flexion limit before the end.
  const auto r = test::RunTool("phri-sim", SimArgs(dir + "/trial", 1e-3) + " --distance 0.24 --direction 90");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("cannot follow the handle") && Catch::Contains("elbow_flexion"));
  CHECK_FALSE(test::FileExists(dir + "/trial/trial.json"));
  CHECK_FALSE(test::FileExists(dir + "/trial/markers.trc"));
}

TEST_CASE("msk-trial: a corrupt or missing input fails with the file named and writes nothing") {
  const std::string dir = test::ScratchDir("msk_trial_bad");
  REQUIRE(test::RunTool("phri-sim", SimArgs(dir + "/trial", 1e-3)).exit_code == 0);
  // A manifest without its files section.
  std::string json = test::ReadText(dir + "/trial/trial.json");
  json = std::regex_replace(json, std::regex("\"files\""), "\"filez\"");
  test::WriteText(dir + "/trial/broken.json", json);
  auto r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/broken.json -o " + dir + "/out1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("broken.json") && Catch::Contains("files"));
  CHECK_FALSE(test::FileExists(dir + "/out1/report.md"));
  // A locked coordinate the model does not have.
  json = test::ReadText(dir + "/trial/trial.json");
  json = std::regex_replace(json, std::regex("\"pro_sup\""), "\"pronation\"");
  test::WriteText(dir + "/trial/badlock.json", json);
  r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/badlock.json -o " + dir + "/out3");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("badlock.json") && Catch::Contains("arm_edits") && Catch::Contains("pronation"));
  CHECK_FALSE(test::FileExists(dir + "/out3/report.md"));
  // A missing marker file.
  std::filesystem::remove(dir + "/trial/markers.trc");
  r = test::RunTool("msk-trial", "--manifest " + dir + "/trial/trial.json -o " + dir + "/out2");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("markers.trc"));
  CHECK_FALSE(test::FileExists(dir + "/out2/report.md"));
  CHECK_FALSE(test::FileExists(dir + "/out2/ik.mot"));
}

TEST_CASE("phri-sim: the reach lasts Fitts' a + b log2(2D/W) (thesis Table 4.1 means by default, --fitts-a/--fitts-b per participant)") {
  const std::string dir = test::ScratchDir("phri_sim_fitts");
  struct Case {
    std::string flags;
    double a, b;
  };
  // Participant 4 of Table 4.1 (a 0.26 s, b 0.55 s/bit) and the table's mean (0.894, 0.155).
  for (const Case& c : {Case{"", 0.894, 0.155}, Case{" --fitts-a 0.26 --fitts-b 0.55", 0.26, 0.55}}) {
    const std::string out = dir + "/t" + std::to_string(c.a);
    auto r = test::RunTool("phri-sim", SimArgs(out, 0) + c.flags);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const msk::Table q = msk::ReadStorage(out + "/truth_coordinates.mot");
    const double span = q.time[q.time.size() - 1] - q.time[0], expected = 2 * 0.25 + c.a + c.b * std::log2(2 * 0.18 / 0.0375);
    INFO("trial " << span << " s, expected " << expected << " s (0.25 s of rest either side)");
    CHECK(std::abs(span - expected) < 0.011);
  }
}

TEST_CASE("phri-mp train/infer/eval and msk-trial --intent-model: trained on trials to two targets, pHRIP tells a new trial's target from its first 30 %") {
  const std::string dir = test::ScratchDir("trial_intent");
  // Demonstrations: 180 mm reaches to 45° and to 135°, three people each (Fitts intercepts).
  std::string trials;
  for (const char* direction : {"45", "135"})
    for (const char* a : {"0.7", "0.9", "1.1"}) {
      const std::string out = dir + "/demo_" + direction + "_" + a;
      const auto r = test::RunTool("phri-sim", SimArgs(out, 1e-3) + " --direction " + direction + " --fitts-a " + a);
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
      trials += (trials.empty() ? "" : ",") + out + "/trial.json";
    }
  auto r = test::RunTool("phri-mp", "train --trials " + trials + " -o " + dir + "/model.json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // A new person reaching to 135°.
  r = test::RunTool("phri-sim", SimArgs(dir + "/test", 1e-3) + " --direction 135 --fitts-a 0.8 --seed 9");
  REQUIRE(r.exit_code == 0);
  r = test::RunTool("phri-mp", "infer --model " + dir + "/model.json --trial " + dir + "/test/trial.json --fraction 0.3 -o " + dir + "/intent.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const double rmse = Number(r.err, "continuation RMSE "), prior = Number(r.err, "(prior mean ");
  // The prior mean goes between the two targets (~85 mm off); the forces of the first 30 % pick the target.
  CHECK(prior > 50);
  CHECK(rmse < 15);
  const msk::Table intent = msk::ReadStorage(dir + "/intent.sto");
  CHECK(intent.labels == std::vector<std::string>{"x", "y", "z"});  // the grip point in 3-D by default
  CHECK(intent.num_frames() > 50);
  // --samples: the posterior's samples, their mean next to the inferred one and a band round it
  // that holds the observed start and opens along the continuation.
  r = test::RunTool("phri-mp", "infer --model " + dir + "/model.json --trial " + dir + "/test/trial.json --fraction 0.3 --samples 300 -o " + dir +
                                   "/intent_band.sto");
  REQUIRE(r.exit_code == 0);
  const msk::Table band = msk::ReadStorage(dir + "/intent_band.sto");
  REQUIRE(band.labels == std::vector<std::string>{"x", "y", "z", "x_mean", "y_mean", "z_mean", "x_lower", "y_lower", "z_lower", "x_upper", "y_upper",
                                                  "z_upper"});
  REQUIRE(band.num_frames() == intent.num_frames());
  CHECK((band.values.leftCols(3) - intent.values).cwiseAbs().maxCoeff() == 0);  // the same mean inference
  const Eigen::Index last = band.num_frames() - 1;
  double worst_mean = 0;
  for (Eigen::Index f = 0; f <= last; ++f)
    for (int d = 0; d < 3; ++d) {
      CHECK(band.values(f, 6 + d) <= band.values(f, 9 + d));
      worst_mean = std::max(worst_mean, std::abs(band.values(f, 3 + d) - band.values(f, d)));
    }
  CHECK(worst_mean < 5e-3);  // 300 samples' mean against the posterior mean's rollout, m
  CHECK(band.values(0, 9) - band.values(0, 6) < 1e-9);        // the observed start is known
  CHECK(band.values(last, 9) - band.values(last, 6) > 1e-3);  // the end is not
  r = test::RunTool("msk-trial", "--manifest " + dir + "/test/trial.json --intent-model " + dir + "/model.json --intent-samples 50 -o " + dir + "/out_band");
  REQUIRE(r.exit_code == 0);
  CHECK(msk::ReadStorage(dir + "/out_band/intent.sto").num_columns() == 12);
  // The same trials in the robot's plane, and in its joint space (pHRIP-q, scored through FK):
  // both tell the target too.
  for (const char* space : {"planar", "joints"}) {
    INFO(space);
    const std::string model = dir + "/model_" + space + ".json";
    r = test::RunTool("phri-mp", "train --space " + std::string(space) + " --trials " + trials + " -o " + model);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    r = test::RunTool("phri-mp", "infer --model " + model + " --trial " + dir + "/test/trial.json --fraction 0.3 -o " + dir + "/intent_" + space + ".sto");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(Number(r.err, "continuation RMSE ") < 15);
    const msk::Table t = msk::ReadStorage(dir + "/intent_" + space + ".sto");
    if (std::string(space) == "planar") CHECK(t.labels == std::vector<std::string>{"x", "y"});
    else CHECK(t.labels == std::vector<std::string>{"right_j0", "right_j1", "right_j2", "right_j3", "right_j4", "right_j5", "right_j6", "x", "y", "z"});
  }
  // eval over test trials: a row per trial, fraction and method (prior, IP, pHRIP-F, pHRIP-FT).
  r = test::RunTool("phri-mp", "eval --model " + dir + "/model.json --trials " + dir + "/test/trial.json --fractions 0.2,0.3 -o " + dir + "/eval");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string table = test::ReadText(dir + "/eval/intent_eval_trials.csv");
  CHECK(std::count(table.begin(), table.end(), '\n') == 1 + 2 * 4);
  const std::string summary = test::ReadText(dir + "/eval/intent_eval.md");
  CHECK_THAT(summary, Catch::Contains("| pHRIP (force) | 30 % | ") && Catch::Contains("| IP (trajectory) | 20 % | "));
  // The whole trial as the partial observation: a trajectory, nothing to score.
  r = test::RunTool("phri-mp", "infer --model " + dir + "/model.json --trial " + dir + "/test/trial.json --fraction 1 -o " + dir + "/all.sto");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("nothing left to score"));
  // msk-trial runs the same inference as its intent step.
  r = test::RunTool("msk-trial", "--manifest " + dir + "/test/trial.json --intent-model " + dir + "/model.json -o " + dir + "/out");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string rep = test::ReadText(dir + "/out/report.md");
  CHECK(Number(rep, "| inferred | ") == Approx(rmse).margin(0.06));
  CHECK(test::FileExists(dir + "/out/intent.sto"));
  // A model file that is not one: the file named, exit 2, nothing written.
  test::WriteText(dir + "/bad.json", "{\"format\": \"something else\"}");
  r = test::RunTool("msk-trial", "--manifest " + dir + "/test/trial.json --intent-model " + dir + "/bad.json -o " + dir + "/out_bad");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.json") && Catch::Contains("not a pHRIP model"));
  CHECK_FALSE(test::FileExists(dir + "/out_bad/report.md"));
  r = test::RunTool("phri-mp", "train --trials " + dir + "/test/trial.json -o " + dir + "/one.json");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("at least 2"));
}

TEST_CASE("msk-trial: the demo trial on a participant's model from msk-model thesis-arm meets every acceptance figure") {
  // scripts/demo.sh: the participant's arm (0.31 m humerus, 0.27 m forearm, 75 kg) used as it is.
  const std::string dir = test::ScratchDir("msk_trial_participant");
  auto r = test::RunTool("msk-model", "thesis-arm -m " + test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim") +
                                          " --humerus 0.31 --forearm 0.27 --body-mass 75 -o " + dir + "/arm.osim");
  REQUIRE(r.exit_code == 0);
  const std::string rep =
      SimulateAndAnalyse(dir, "--model " + dir + "/arm.osim --arm-model as-given --robot " + test::ProjectPath("models/sawyer/sawyer.urdf") + " --handle " +
                                  test::ProjectPath("models/sawyer/handle.json") + " --marker-noise 0.001 --distance 0.18 --width 0.0375 -o " + dir + "/trial");
  INFO(rep);
  CHECK_THAT(rep, Catch::Contains("arm.osim"));
  CheckAcceptance(rep);
}

TEST_CASE("phri-mp in 3-D: reaches whose targets differ only in height are told apart at 30 % observed, where the planar model cannot") {
  const std::string dir = test::ScratchDir("trial_intent_height");
  // Demonstrations: 180 mm reaches straight ahead (90°), 20° up and 20° down (the targets 123 mm
  // apart in height, the same in the plane), three people each.
  std::string trials;
  for (const char* elevation : {"20", "-20"})
    for (const char* a : {"0.7", "0.9", "1.1"}) {
      const std::string out = dir + "/demo_" + elevation + "_" + a;
      const auto r = test::RunTool("phri-sim", SimArgs(out, 1e-3) + " --direction 90 --elevation " + elevation + " --fitts-a " + a);
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
      trials += (trials.empty() ? "" : ",") + out + "/trial.json";
    }
  for (const char* elevation : {"20", "-20"}) {
    const auto r = test::RunTool("phri-sim", SimArgs(dir + "/test_" + elevation, 1e-3) + " --direction 90 --elevation " + elevation + " --fitts-a 0.8 --seed 9");
    REQUIRE(r.exit_code == 0);
  }
  std::map<std::string, Eigen::RowVectorXd> end;  // "<space> <elevation>" → last generated grip point
  for (const char* space : {"cartesian", "planar"}) {
    const std::string model = dir + "/model_" + space + ".json";
    auto r = test::RunTool("phri-mp", "train --space " + std::string(space) + " --trials " + trials + " -o " + model);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    for (const char* elevation : {"20", "-20"}) {
      const std::string out = dir + "/intent_" + space + "_" + elevation + ".sto";
      r = test::RunTool("phri-mp", "infer --model " + model + " --trial " + dir + "/test_" + elevation + "/trial.json --fraction 0.3 -o " + out);
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
      if (std::string(space) == "cartesian") CHECK(Number(r.err, "endpoint ") < 10);  // mm, in 3-D
      const msk::Table t = msk::ReadStorage(out);
      end[std::string(space) + " " + elevation] = t.values.row(t.num_frames() - 1);
    }
  }
  const double height = end["cartesian 20"](2) - end["cartesian -20"](2);
  const double planar_gap = (end["planar 20"] - end["planar -20"]).norm();
  INFO("3-D: the inferred ends " << 1e3 * height << " mm apart in height (targets 123 mm); planar: " << 1e3 * planar_gap << " mm apart");
  CHECK(height > 0.1);
  CHECK(planar_gap < 1e-3);  // the same forces and path in the plane: the same inference for both
}
