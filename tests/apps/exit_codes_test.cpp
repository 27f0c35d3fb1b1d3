// The exit-code contract of every tool (README): 0 ok, 1 some frame failed or an internal
// error, 2 bad usage or bad input, with one `tool: error:` line on stderr and no crash.

#include <catch2/catch.hpp>
#include <filesystem>
#include <cstdlib>
#include <string>
#include <vector>

#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// One line, the tool's error prefix, exit 2, no signal.
void CheckBadInput(const std::string& tool, const test::ToolResult& r, const std::string& mentions) {
  INFO(tool << ": " << r.err);
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK(Lines(r.err) == 1);
  CHECK(r.err.rfind(tool + ": error: ", 0) == 0);
  if (!mentions.empty()) CHECK_THAT(r.err, Catch::Contains(mentions));
}

}  // namespace

TEST_CASE("exit codes: every tool answers --help with 0 and bad usage or a missing file with one error line and 2") {
  const std::string dir = test::ScratchDir("exit_codes");
  const std::string missing = dir + "/no_such_file";
  const std::string arm = test::ProjectPath("models/arm26/arm26.osim"), urdf = test::ProjectPath("models/sawyer/sawyer.urdf");
  struct Case {
    std::string tool, missing_args, mentions;
  };
  const std::vector<Case> cases = {
      {"msk-convert", "--markers " + missing + " -o " + dir + "/x.trc", "no_such_file"},
      {"msk-emg", "process --emg " + missing + " -o " + dir + "/x", "no_such_file"},
      {"msk-fk", "--model " + missing + " --coordinates " + missing + " -o " + dir + "/x.trc", "no_such_file"},
      {"msk-id", "--model " + arm + " --coordinates " + missing + " -o " + dir + "/x.sto", "no_such_file"},
      {"msk-ik", "--model " + arm + " --markers " + missing + " -o " + dir + "/x.mot", "no_such_file"},
      {"msk-ma", "--model " + missing + " --coordinates " + missing + " -o " + dir + "/x", "no_such_file"},
      {"msk-so", "--model " + arm + " --coordinates " + missing + " -o " + dir + "/x", "no_such_file"},
      {"msk-trial", "--manifest " + missing + " -o " + dir + "/x", "no_such_file"},
      {"phri-assess", "fitts --trials " + missing + " -o " + dir + "/x", "no_such_file"},
      {"phri-mp", "infer --model " + missing + " --trial " + missing + " -o " + dir + "/x.sto", "no_such_file"},
      {"phri-robot", "fk --robot " + urdf + " --joints " + missing + " -o " + dir + "/x.csv", "no_such_file"},
      {"phri-sim", "--model " + missing + " --robot " + urdf + " --handle " + missing + " -o " + dir + "/x", "no_such_file"},
  };
  for (const Case& c : cases) {
    const auto help = test::RunTool(c.tool, "--help");
    INFO(c.tool);
    CHECK(help.exit_code == 0);
    CHECK_THAT(help.out, Catch::Contains("--help"));
    CheckBadInput(c.tool, test::RunTool(c.tool, "--no-such-flag"), "");
    CheckBadInput(c.tool, test::RunTool(c.tool, c.missing_args), c.mentions);
  }
}

TEST_CASE("exit codes: an error that echoes a huge input token stays one short line") {
  const std::string dir = test::ScratchDir("exit_codes_long");
  // A .mot whose first value is a 200 000-digit number.
  test::WriteText(dir + "/huge.mot", "c\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tr_elbow_flex\n0\t" +
                                         std::string(200000, '7') + "x\n");
  const auto r = test::RunTool("msk-id", "--model " + test::ProjectPath("models/arm26/arm26.osim") + " --coordinates " + dir + "/huge.mot -o " + dir + "/x.sto");
  INFO(r.err.substr(0, 400));
  CHECK(r.exit_code == 2);
  CHECK(Lines(r.err) == 1);
  CHECK(r.err.size() < 1000);
  CHECK_FALSE(test::FileExists(dir + "/x.sto"));
}

TEST_CASE("exit codes: an output that would overwrite an input is refused and the input survives") {
  const std::string dir = test::ScratchDir("exit_codes_overwrite");
  const std::string model = dir + "/arm26.osim", ik = dir + "/ik.mot";
  test::WriteText(model, test::ReadText(test::ProjectPath("models/arm26/arm26.osim")));
  test::WriteText(ik, test::ReadText(test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot")));
  const std::string model_text = test::ReadText(model), ik_text = test::ReadText(ik);
  const std::string trc = test::ReferencePath("data/arm26_tutorial/arm26_elbow_flex.trc");
  for (const auto& [tool, args] : std::vector<std::pair<std::string, std::string>>{
           {"msk-id", "--model " + model + " --coordinates " + ik + " -o " + ik},
           {"msk-fk", "--model " + model + " --coordinates " + ik + " -o " + model},
           {"msk-ik", "--model " + model + " --markers " + trc + " -o " + model},
           {"msk-convert", "--coordinates " + ik + " -o " + dir + "/../" + std::filesystem::path(dir).filename().string() + "/ik.mot"}}) {
    const auto r = test::RunTool(tool, args);
    CheckBadInput(tool, r, "is also an input");
  }
  CHECK(test::ReadText(model) == model_text);
  CHECK(test::ReadText(ik) == ik_text);
}

TEST_CASE("outputs: concurrent runs into one folder leave one run's complete set, never a mixture") {
  const std::string dir = test::ScratchDir("outputs_concurrent");
  const std::string tool = std::string(MSK_BINARY_DIR) + "/apps/msk-so";
  const std::string args = " --model " + test::ProjectPath("models/arm26/arm26.osim") + " --coordinates " +
                           test::ReferencePath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot") + " -q -o " + dir + "/out";
  for (int round = 0; round < 5; ++round) {
    // Four runs at once, each over a different time range: their files differ in row count.
    std::string cmd = "(";
    for (int k = 0; k < 4; ++k) cmd += tool + args + " --time-range 0 " + std::to_string(0.2 + 0.2 * k) + " & ";
    cmd += "wait) >/dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string base = dir + "/out/arm26_StaticOptimization_";
    const int rows = msk::ReadStorage(base + "activation.sto").num_frames();
    INFO("round " << round);
    CHECK(msk::ReadStorage(base + "force.sto").num_frames() == rows);
    CHECK(msk::ReadStorage(base + "status.sto").num_frames() == rows);
  }
}
