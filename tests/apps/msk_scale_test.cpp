#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/osim_file.hpp"
#include "msk/io/scale_setup_file.hpp"
#include "msk/io/storage_file.hpp"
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

TEST_CASE("msk-scale: a from_file coordinate task holds the placement pose at the coordinate file's value at the time range's start") {
  // Rajagopal's marker placement with knee_angle_r also pulled (weight 1e4) towards a coordinate
  // file's line 10° + 20°/s · t: the placed pose equals the one a manual_value of 10° (the line
  // at the range's start, 0 s) gives, and differs from 12° (its end, 0.1 s).
  const std::string dir = test::ScratchDir("scale_from_file");
  const std::string scale = test::ReferencePath(kScale);
  std::string setup = test::ReadText(scale + "scale_setup_walk.xml");
  auto replace = [&](std::string& s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    REQUIRE(at != std::string::npos);
    s.replace(at, from.size(), to);
  };
  replace(setup, "<model_file>subject_scaled_walk.osim</model_file>", "<model_file>" + scale + "subject_scaled_walk.osim</model_file>");
  replace(setup, "<marker_file>../ExpData/static_walk_2.trc</marker_file>", "<marker_file>" + scale + "../ExpData/static_walk_2.trc</marker_file>");
  const size_t placer = setup.find("<MarkerPlacer>");
  REQUIRE(placer != std::string::npos);
  const size_t objects_end = setup.find("</objects>", placer);
  auto with_task = [&](const std::string& value) {
    std::string s = setup;
    s.insert(objects_end, "<IKCoordinateTask name=\"knee_angle_r\"><apply>true</apply><weight>1e4</weight>" + value + "</IKCoordinateTask>\n");
    return s;
  };
  std::string from_file = with_task("<value_type>from_file</value_type>");
  replace(from_file, "<coordinate_file />", "<coordinate_file>" + dir + "/knee.mot</coordinate_file>");
  test::WriteText(dir + "/from_file.xml", from_file);
  test::WriteText(dir + "/at_start.xml", with_task("<value_type>manual_value</value_type><value>10</value>"));
  test::WriteText(dir + "/at_end.xml", with_task("<value_type>manual_value</value_type><value>12</value>"));
  std::string knee = "knee\nversion=1\nnRows=21\nnColumns=2\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n";
  for (int k = 0; k <= 20; ++k) knee += std::to_string(0.05 * k) + "\t" + std::to_string(10 + 20 * 0.05 * k) + "\n";
  test::WriteText(dir + "/knee.mot", knee);
  auto pose = [&](const std::string& name) {
    const std::string out = dir + "/" + name;
    const auto r = test::RunTool("msk-scale", "--setup " + dir + "/" + name + ".xml --results-dir " + out + " -o " + out + "/final.osim");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const msk::Table t = msk::ReadStorage(out + "/scale_output_walk.mot");
    Eigen::VectorXd q(t.num_columns());
    for (int c = 0; c < t.num_columns(); ++c) q[c] = t.values(0, c);
    return std::make_pair(q, t.GetColumn("/jointset/walker_knee_r/knee_angle_r/value"));
  };
  const auto [file_q, knee_column] = pose("from_file");
  const auto start_q = pose("at_start").first, end_q = pose("at_end").first;
  WARN("knee placed at " << file_q[knee_column] * 180 / M_PI << " deg; pose differs from the manual 10 deg one by " << (file_q - start_q).cwiseAbs().maxCoeff()
                         << " and from the 12 deg one by " << (file_q - end_q).cwiseAbs().maxCoeff());
  CHECK(std::abs(file_q[knee_column] * 180 / M_PI - 10) < 0.05);
  CHECK((file_q - start_q).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((file_q - end_q).cwiseAbs().maxCoeff() > 1e-3);
}
