// Inputs that once crashed, stalled or passed silently with wrong numbers (issue 21's audit):
// each is now one error line naming the file, exit 2, within the test's time, and no output.

#include <catch2/catch.hpp>
#include <string>

#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

void CheckRefused(const test::ToolResult& r, const std::string& file, const std::string& mentions) {
  INFO(r.err);
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 2);
  // One error line (warnings about the model may come before it).
  int errors = 0;
  for (size_t at = r.err.find(": error: "); at != std::string::npos; at = r.err.find(": error: ", at + 1)) ++errors;
  CHECK(errors == 1);
  CHECK(r.err.back() == '\n');
  CHECK(r.err.find('\n', r.err.find(": error: ")) == r.err.size() - 1);  // nothing after the error line
  CHECK_THAT(r.err, Catch::Contains(file) && Catch::Contains(mentions));
}

}  // namespace

TEST_CASE("bad inputs: corrupt numbers in marker, motion, load, setup, model and table files are refused where they are read") {
  const std::string dir = test::ScratchDir("bad_inputs");
  const std::string arm = test::ProjectPath("models/arm26/arm26.osim");
  const std::string trc = test::ReadText(test::ReferencePath("data/arm26_tutorial/arm26_elbow_flex.trc"));
  const std::string mot = test::ReadText(test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot"));
  // A marker coordinate of 1e308 (froze the IK on one pose, status ok).
  test::WriteText(dir + "/huge.trc", Replace(trc, "839.50547557", "1e308"));
  CheckRefused(test::RunTool("msk-ik", "--model " + arm + " --markers " + dir + "/huge.trc -o " + dir + "/ik.mot"), "huge.trc", "beyond");
  // Marker times that go back.
  test::WriteText(dir + "/back.trc", Replace(trc, "2\t0.008333333", "2\t-0.5"));
  CheckRefused(test::RunTool("msk-ik", "--model " + arm + " --markers " + dir + "/back.trc -o " + dir + "/ik.mot"), "back.trc", "time must increase");
  CHECK_FALSE(test::FileExists(dir + "/ik.mot"));
  // A NaN coordinate, and times that repeat, in a motion.
  const size_t row = mot.find("\n", mot.find("endheader") + 10);  // the label row's end
  std::string nan_mot = mot;
  const size_t first_value = nan_mot.find('\t', row + 1);
  nan_mot.replace(first_value + 1, nan_mot.find('\t', first_value + 1) - first_value - 1, "nan");
  test::WriteText(dir + "/nan.mot", nan_mot);
  for (const std::string tool : {"msk-id", "msk-fk", "msk-ma"})
    CheckRefused(test::RunTool(tool, "--model " + arm + " --coordinates " + dir + "/nan.mot -o " + dir + "/out." + (tool == "msk-fk" ? "trc" : "sto")),
                 "nan.mot", "not finite");
  // External loads of 1e308 N (made every SO frame take seconds).
  const std::string R = test::ReferencePath("reference/opensim-4.6/mobl/inputs");
  test::WriteText(dir + "/hand_load_ExternalLoads.xml", test::ReadText(R + "/hand_load_ExternalLoads.xml"));
  test::WriteText(dir + "/hand_load.mot", Replace(test::ReadText(R + "/hand_load.mot"), "0.01000000\t0\t-20", "0.01000000\t0\t-1e308"));
  CheckRefused(test::RunTool("msk-id", "--model " + test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim") + " --coordinates " +
                                           test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot") + " --external-loads " + dir +
                                           "/hand_load_ExternalLoads.xml -o " + dir + "/id.sto"),
               "hand_load.mot", "beyond");
  // An SO setup with activation exponent 0 ("solved" every frame).
  const std::string so_dir = test::ReferencePath("reference/opensim-4.6/arm26/SO_nonphysiological");
  std::string setup = test::ReadText(so_dir + "/arm26_Setup_StaticOptimization_used.xml");
  const size_t e0 = setup.find("<activation_exponent>"), e1 = setup.find("</activation_exponent>");
  REQUIRE(e0 != std::string::npos);
  setup.replace(e0, e1 - e0, "<activation_exponent>0");
  test::WriteText(dir + "/so_setup.xml", setup);
  CheckRefused(test::RunTool("msk-so", "--setup " + dir + "/so_setup.xml --model " + arm + " --coordinates " +
                                           test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot") + " -o " + dir + "/so"),
               "so_setup.xml", "activation_exponent");
  // A joint axis of NaN (Simbody's assertion aborted msk-id) and a muscle of 1e308 N.
  const std::string osim = test::ReadText(arm);
  test::WriteText(dir + "/nan_axis.osim", Replace(osim, "<axis>0 1 0</axis>", "<axis>nan 1 0</axis>"));
  CheckRefused(test::RunTool("msk-id", "--model " + dir + "/nan_axis.osim --coordinates " + dir + "/../bad_inputs/nan.mot -o " + dir + "/id.sto"),
               "nan_axis.osim", "NaN");
  test::WriteText(dir + "/strong.osim", Replace(osim, "<max_isometric_force>798.51999999999998", "<max_isometric_force>1e308"));
  CheckRefused(test::RunTool("msk-so", "--model " + dir + "/strong.osim --coordinates " +
                                           test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot") + " -o " + dir + "/so2"),
               "strong.osim", "max_isometric_force");
  // NaN cells in a path (crashed lwss's DTW).
  test::WriteText(dir + "/model.csv", "0,0\n1,1\n2,2\n3,3\n");
  test::WriteText(dir + "/path.csv", "0,0\n1,nan\n2,2\n3,3\n");
  CheckRefused(test::RunTool("phri-assess", "lwss --model " + dir + "/model.csv --paths " + dir + "/path.csv -o " + dir + "/s.csv"), "path.csv", "not finite");
  CHECK_FALSE(test::FileExists(dir + "/s.csv"));
  CHECK_FALSE(test::FileExists(dir + "/id.sto"));
}

TEST_CASE("bad inputs: found by scripts/mutate_cli.py — parallel joint axes, infinite CSV cells, control bytes in a token") {
  const std::string dir = test::ScratchDir("bad_inputs_mutants");
  const std::string arm = test::ProjectPath("models/arm26/arm26.osim");
  const std::string mot = test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot");
  // Two elbow rotation axes that move (rotation2 given a constant 0.1 rad) and are 1e-8 from
  // parallel: Simbody asserts (|a x b| > 1e-5) and aborted msk-id and msk-so.
  const std::string osim = test::ReadText(arm);
  const size_t r_elbow = osim.find("<CustomJoint name=\"r_elbow\"");
  REQUIRE(r_elbow != std::string::npos);
  std::string parallel = osim;
  const size_t second = parallel.find("<axis>0 1 0</axis>", r_elbow);
  REQUIRE(second != std::string::npos);
  parallel.replace(second, 18, "<axis>0.049400010000000001 0.036600010000000002 0.99810826</axis>");
  const size_t value = parallel.find("<value>0</value>", second);
  parallel.replace(value, 16, "<value>0.1</value>");
  test::WriteText(dir + "/parallel.osim", parallel);
  for (const std::string tool : {"msk-id", "msk-so"})
    CheckRefused(test::RunTool(tool, "--model " + dir + "/parallel.osim --coordinates " + mot + " -o " + dir + "/out_" + tool), "parallel.osim",
                 "parallel or coplanar");
  // Unused (constant zero) shoulder translation axes made parallel, as the fuzzer did
  // (<axis>0 -1e6 1</axis> against 0 1 0): replaced by independent directions, as OpenSim does;
  // the generalized forces are those of the original model.
  std::string unused = osim;
  const size_t t3 = unused.find("<axis>0 0 1</axis>", unused.find("<CustomJoint name=\"r_shoulder\""));
  REQUIRE(t3 < r_elbow);
  unused.replace(t3, 18, "<axis>0 -1e6 1</axis>");
  test::WriteText(dir + "/unused.osim", unused);
  const auto a = test::RunTool("msk-id", "--model " + dir + "/unused.osim --coordinates " + mot + " -o " + dir + "/id_unused.sto");
  const auto b = test::RunTool("msk-id", "--model " + arm + " --coordinates " + mot + " -o " + dir + "/id_original.sto");
  INFO(a.err);
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  CHECK(test::ReadText(dir + "/id_unused.sto") == test::ReadText(dir + "/id_original.sto"));
  // An infinite movement time (the t-test's continued fraction never converged: exit 1).
  std::string fitts = "participant,D,W,movement_time\n";
  for (int p = 1; p <= 2; ++p)
    for (const int d : {100, 200, 300})
      for (const int w : {10, 20, 40}) fitts += std::to_string(p) + "," + std::to_string(d) + "," + std::to_string(w) + "," + std::to_string(0.3 + 0.015 * d / w + 0.1 * p) + "\n";
  test::WriteText(dir + "/fitts.csv", fitts + "2,300,40,inf\n");
  CheckRefused(test::RunTool("phri-assess", "fitts --trials " + dir + "/fitts.csv -o " + dir + "/fitts"), "fitts.csv:20:", "infinite");
  CHECK_FALSE(test::FileExists(dir + "/fitts_fit.csv"));
  // A participant id that is no integer.
  test::WriteText(dir + "/fitts2.csv", fitts + "1e11,300,40,1\n");
  CheckRefused(test::RunTool("phri-assess", "fitts --trials " + dir + "/fitts2.csv -o " + dir + "/fitts"), "fitts2.csv:20", "integer id");
  // Bytes that are control characters or not UTF-8 in a number: one line, escaped.
  test::WriteText(dir + "/ctrl.csv", std::string("0,0\n1,1\n0.\x0c\xff\x0b" "5,2\n3,3\n"));
  const auto r = test::RunTool("phri-assess", "lwss --model " + dir + "/ctrl.csv --paths " + dir + "/ctrl.csv -o " + dir + "/s.csv");
  CheckRefused(r, "ctrl.csv:3", "\\x0c\\xff\\x0b");
  for (const char c : r.err) CHECK_FALSE(((c >= 0 && c < 0x20 && c != '\n' && c != '\t') || c == 0x7f));
}
