#include <catch2/catch.hpp>

#include "msk/io/trc_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

TEST_CASE("msk-fk: markers along the MoBL synthetic motion equal OpenSim's within 0.01 mm") {
  const std::string dir = test::ScratchDir("fk_ok");
  const std::string motion = test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot");
  const auto r = test::RunTool("msk-fk", "--model " + test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim") +
                                             " --coordinates " + motion + " -o " + dir + "/m.trc --bodies " + dir + "/b.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto ours = msk::ReadTrc(dir + "/m.trc");
  const auto ref = msk::ReadTrc(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_markers.trc"));
  REQUIRE(ours.num_frames() == ref.num_frames());
  double worst = 0;
  for (int k = 0; k < ref.num_markers(); ++k) {
    const int m = ours.FindMarker(ref.marker_names[k]);
    REQUIRE(m >= 0);
    for (int f = 0; f < ref.num_frames(); ++f) worst = test::Worst(worst, (ours.position(f, m) - ref.position(f, k)).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 0.01);  // mm
  CHECK(test::FileExists(dir + "/b.sto"));
}

TEST_CASE("msk-fk: a model with an error exits 2 naming its line and writes nothing") {
  const std::string dir = test::ScratchDir("fk_bad");
  test::WriteText(dir + "/bad.osim", "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<Model name=\"x\">\n<Widget/>\n</Model>\n</OpenSimDocument>\n");
  test::WriteText(dir + "/m.mot", "x\nendheader\ntime\tq\n0\t1\n");
  const auto r = test::RunTool("msk-fk", "--model " + dir + "/bad.osim --coordinates " + dir + "/m.mot -o " + dir + "/out.trc");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("error: " + dir + "/bad.osim:4: unsupported model element <Widget>"));
  CHECK_FALSE(test::FileExists(dir + "/out.trc"));
}
