#include <catch2/catch.hpp>

#include "msk/io/osim_file.hpp"
#include "msk/io/scale_setup_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {
const std::string kScale = "reference/opensim-models/rajagopal2016/pipeline_walk/Scale/";
}

TEST_CASE("msk-scale: the Rajagopal scaleOnly setup writes the scaled model, scale set, static pose and marker set") {
  const std::string dir = test::ScratchDir("scale_ok");
  const auto r = test::RunTool("msk-scale", "--setup " + test::ReferencePath(kScale + "scale_setup_walk_scaleOnly.xml") + " --results-dir " + dir +
                                                " -o " + dir + "/final.osim");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("scaled 22 bodies (total mass 85.0668 kg)"));
  for (const char* f : {"/final.osim", "/scaleSet_applied_walk.xml", "/scale_output_walk.mot", "/subject_scaled_walk_markerset.xml"})
    CHECK(test::FileExists(dir + f));
  const std::vector<msk::BodyScale> scales = msk::ReadScaleSet(dir + "/scaleSet_applied_walk.xml");
  const std::vector<msk::BodyScale> opensim = msk::ReadScaleSet(test::ReferencePath("reference/opensim-models/rajagopal2016/pipeline_walk/osim46/scaleSet_applied_walk.xml"));
  int compared = 0;
  for (const auto& a : scales)
    for (const auto& b : opensim)
      if (a.segment == b.segment) {
        ++compared;
        CHECK((a.factors - b.factors).cwiseAbs().maxCoeff() < 5e-6);  // OpenSim prints 6 digits
      }
  CHECK(compared == 23);
  // The final model (markers placed) reads back and keeps the placed markers.
  const msk::Model placed = msk::ReadOsim(dir + "/final.osim");
  CHECK(placed.markers.size() == 64);
}

TEST_CASE("msk-scale: a bad setup exits 2 naming file and line, and writes nothing") {
  const std::string dir = test::ScratchDir("scale_bad");
  test::WriteText(dir + "/setup.xml",
                  "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<ScaleTool name=\"s\">\n"
                  "<GenericModelMaker><model_file>" + test::ReferencePath("models/arm26/arm26.osim") + "</model_file></GenericModelMaker>\n"
                  "<ModelScaler><scaling_order>measurements manualScael</scaling_order>\n"
                  "<output_model_file>out.osim</output_model_file></ModelScaler>\n</ScaleTool>\n</OpenSimDocument>\n");
  const auto r = test::RunTool("msk-scale", "--setup " + dir + "/setup.xml");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::StartsWith("msk-scale: error: " + dir + "/setup.xml:5:") && Catch::Contains("manualScael"));
  CHECK_FALSE(test::FileExists(dir + "/out.osim"));
  CHECK(test::RunTool("msk-scale", "--help").exit_code == 0);
  CHECK(test::RunTool("msk-scale", "").exit_code == 2);  // --setup is required
}
