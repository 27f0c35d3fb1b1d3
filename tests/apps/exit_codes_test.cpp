// The exit-code contract of every tool (README): 0 ok, 1 some frame failed or an internal
// error, 2 bad usage or bad input, with one `tool: error:` line on stderr and no crash.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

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
