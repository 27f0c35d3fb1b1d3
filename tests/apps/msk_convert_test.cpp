#include <catch2/catch.hpp>

#include "msk/io/trc_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

TEST_CASE("msk-convert: converts the tutorial markers to metres and prints a summary") {
  const std::string dir = test::ScratchDir("convert_ok");
  const auto r = test::RunTool("msk-convert", "--markers " + test::ProjectPath("data/arm26_tutorial/arm26_elbow_flex.trc") +
                                                  " --units m -o " + dir + "/m.trc");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("121 frames x 3 markers") && Catch::Contains("mm -> m"));
  const auto mm = msk::ReadTrc(test::ProjectPath("data/arm26_tutorial/arm26_elbow_flex.trc"));
  const auto m = msk::ReadTrc(dir + "/m.trc");
  CHECK(m.units == msk::LengthUnit::kMetre);
  CHECK(m.positions(10, 4) == Approx(mm.positions(10, 4) * 1e-3).epsilon(1e-15));
}

TEST_CASE("msk-convert: bad input exits 2 with file:line and writes nothing") {
  const std::string dir = test::ScratchDir("convert_bad");
  test::WriteText(dir + "/bad.mot", "Coordinates\nnRows=1\nnColumns=2\nendheader\ntime\ta\n0\toops\n");
  const auto r = test::RunTool("msk-convert", "--coordinates " + dir + "/bad.mot -o " + dir + "/out.mot");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::StartsWith("msk-convert: error: " + dir + "/bad.mot:6:"));
  CHECK_FALSE(test::FileExists(dir + "/out.mot"));
}

TEST_CASE("msk-convert: usage errors exit 2, --help and --version exit 0") {
  CHECK(test::RunTool("msk-convert", "--no-such-flag").exit_code == 2);
  CHECK(test::RunTool("msk-convert", "--markers x.trc").exit_code == 2);  // -o missing
  const auto help = test::RunTool("msk-convert", "--help");
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--output") && Catch::Contains("--markers"));
  const auto version = test::RunTool("msk-convert", "--version");
  CHECK(version.exit_code == 0);
  CHECK_THAT(version.out, Catch::Contains("0.1.0"));
}
