// msk-ik on the arm26 tutorial against OpenSim's own IK result, and its error handling.

#include <catch2/catch.hpp>
#include <cmath>
#include <regex>

#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

TEST_CASE("msk-ik: arm26 tutorial equals OpenSim's arm26_InverseKinematics.mot within 0.05 deg") {
  const std::string dir = test::ScratchDir("msk_ik_arm26");
  const std::string d = test::ReferencePath("data/arm26_tutorial");
  // The tutorial's own setup file (tasks, time range); the model from our tree.
  const auto r = test::RunTool("msk-ik", "--setup " + d + "/InverseKinematics/arm26_Setup_InverseKinematics.xml --model " +
                                             test::ProjectPath("models/arm26/arm26.osim") + " --markers " + d +
                                             "/arm26_elbow_flex.trc -o " + dir + "/ik.mot");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table ours = msk::ReadStorage(dir + "/ik.mot"), ref = msk::ReadStorage(d + "/InverseKinematics/arm26_InverseKinematics.mot");
  REQUIRE(ours.num_frames() == ref.num_frames());
  CHECK(ours.in_degrees);
  double worst = 0;
  for (const std::string c : {"r_shoulder_elev", "r_elbow_flex"})
    worst = test::Worst(worst, (ours.values.col(ours.GetColumn(c)) - ref.values.col(ref.GetColumn(c))).cwiseAbs().maxCoeff());
  INFO("worst difference " << worst << " deg");
  CHECK(worst < 0.05);
  const msk::Table err = msk::ReadStorage(dir + "/ik_ik_marker_errors.sto");
  CHECK(err.num_frames() == ref.num_frames());
  CHECK(err.values.col(err.GetColumn("status")).cwiseAbs().maxCoeff() == 0);
  CHECK(err.values.col(err.GetColumn("marker_error_max")).maxCoeff() < 0.005);
}

TEST_CASE("msk-ik: unknown marker weights, a time range outside the data and bad TRC units are clear errors") {
  const std::string dir = test::ScratchDir("msk_ik_bad");
  const std::string d = test::ReferencePath("data/arm26_tutorial");
  const std::string base = "--model " + test::ProjectPath("models/arm26/arm26.osim") + " --markers " + d + "/arm26_elbow_flex.trc -o " + dir + "/ik.mot";
  auto r = test::RunTool("msk-ik", base + " --weights r_acromion=2,R.Knee=1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no marker 'R.Knee'"));
  r = test::RunTool("msk-ik", base + " --time-range 5 6");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("arm26_elbow_flex.trc") && Catch::Contains("outside the data"));
  std::string trc = test::ReadText(d + "/arm26_elbow_flex.trc");
  const auto at = trc.find("\tmm\t");
  REQUIRE(at != std::string::npos);
  trc.replace(at, 4, "\tinch\t");
  test::WriteText(dir + "/inch.trc", trc);
  r = test::RunTool("msk-ik", "--model " + test::ProjectPath("models/arm26/arm26.osim") + " --markers " + dir + "/inch.trc -o " + dir + "/ik.mot");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("inch.trc:3") && Catch::Contains("inch"));
  CHECK_FALSE(test::FileExists(dir + "/ik.mot"));
}

TEST_CASE("msk-ik: a marker whose task does not apply is not tracked, one no task names is tracked at weight 1") {
  // OpenSim's IK: applied tasks give their weight; a marker without any task the default 1.
  const std::string dir = test::ScratchDir("msk_ik_unapplied");
  const std::string d = test::ReferencePath("data/arm26_tutorial");
  const std::string setup = test::ReadText(d + "/InverseKinematics/arm26_Setup_InverseKinematics.xml");
  const auto task = setup.find("<IKMarkerTask name=\"r_humerus_epicondyle\">");
  REQUIRE(task != std::string::npos);
  std::string unapplied = setup;
  const auto apply = unapplied.find("<apply> true </apply>", task);
  REQUIRE(apply != std::string::npos);
  unapplied.replace(apply, std::string("<apply> true </apply>").size(), "<apply> false </apply>");
  test::WriteText(dir + "/unapplied.xml", unapplied);
  std::string untasked = setup;
  untasked.erase(task, untasked.find("</IKMarkerTask>", task) + std::string("</IKMarkerTask>").size() - task);
  test::WriteText(dir + "/untasked.xml", untasked);
  const std::string base = " --model " + test::ProjectPath("models/arm26/arm26.osim") + " --markers " + d + "/arm26_elbow_flex.trc";
  auto run = [&](const std::string& setup_file, const std::string& extra, const std::string& out) {
    const auto r = test::RunTool("msk-ik", "--setup " + dir + "/" + setup_file + base + extra + " -o " + dir + "/" + out);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return msk::ReadStorage(dir + "/" + out);
  };
  const msk::Table off = run("unapplied.xml", "", "a.mot"), zero = run("unapplied.xml", " --weights r_humerus_epicondyle=0", "b.mot");
  const msk::Table none = run("untasked.xml", "", "c.mot"), one = run("unapplied.xml", " --weights r_humerus_epicondyle=1", "d.mot");
  const int c = off.GetColumn("r_shoulder_elev");
  CHECK((off.values.col(c) - zero.values.col(c)).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((none.values.col(c) - one.values.col(c)).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((off.values.col(c) - none.values.col(c)).cwiseAbs().maxCoeff() > 1e-3);
}

namespace {

// A coordinate file of r_elbow_flex = 30° + 40°/s · t at 20 Hz over the tutorial's second,
// in degrees or radians: a straight line, which the natural quintic spline OpenSim fits
// reproduces exactly between its rows.
void WriteElbowFile(const std::string& path, bool degrees) {
  std::string text = "elbow\nversion=1\nnRows=21\nnColumns=2\ninDegrees=" + std::string(degrees ? "yes" : "no") + "\nendheader\ntime\tr_elbow_flex\n";
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.05 * k, deg = 30 + 40 * t;
    text += std::to_string(t) + "\t" + std::to_string(degrees ? deg : deg * M_PI / 180) + "\n";
  }
  test::WriteText(path, text);
}

}  // namespace

TEST_CASE("msk-ik: a from_file coordinate task follows the setup's coordinate file frame by frame, through its spline") {
  const std::string dir = test::ScratchDir("msk_ik_from_file");
  const std::string d = test::ReferencePath("data/arm26_tutorial");
  std::string setup = test::ReadText(d + "/InverseKinematics/arm26_Setup_InverseKinematics.xml");
  const auto end = setup.find("</objects>", setup.find("<IKTaskSet"));
  REQUIRE(end != std::string::npos);
  setup.insert(end, "<IKCoordinateTask name=\"r_elbow_flex\"><apply>true</apply><weight>1e6</weight><value_type>from_file</value_type></IKCoordinateTask>\n");
  const std::string with_file = std::regex_replace(setup, std::regex("<coordinate_file>[^<]*</coordinate_file>"), "<coordinate_file>elbow.mot</coordinate_file>");
  test::WriteText(dir + "/from_file.xml", with_file);
  test::WriteText(dir + "/no_file.xml", setup);
  WriteElbowFile(dir + "/elbow.mot", true);
  WriteElbowFile(dir + "/elbow_rad.mot", false);
  test::WriteText(dir + "/shoulder_only.mot", "s\nversion=1\nnRows=3\nnColumns=2\ninDegrees=yes\nendheader\ntime\tr_shoulder_elev\n0\t1\n0.5\t2\n1\t3\n");
  const std::string base = " --model " + test::ProjectPath("models/arm26/arm26.osim") + " --markers " + d + "/arm26_elbow_flex.trc";
  auto worst_off_line = [&](const msk::Table& t) {
    const int c = t.GetColumn("r_elbow_flex");
    double worst = 0;
    for (int f = 0; f < t.num_frames(); ++f) worst = test::Worst(worst, std::abs(t.values(f, c) - (30 + 40 * t.time[f])));
    return worst;
  };
  // The setup's file (degrees), and a radian file given with --coordinates: both pull the elbow
  // onto the line at every frame, the 120 Hz frames between the file's 20 Hz rows included.
  auto r = test::RunTool("msk-ik", "--setup " + dir + "/from_file.xml" + base + " -o " + dir + "/a.mot");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table a = msk::ReadStorage(dir + "/a.mot");
  r = test::RunTool("msk-ik", "--setup " + dir + "/from_file.xml" + base + " --coordinates " + dir + "/elbow_rad.mot -o " + dir + "/b.mot");
  REQUIRE(r.exit_code == 0);
  const msk::Table b = msk::ReadStorage(dir + "/b.mot");
  REQUIRE(a.num_frames() == 121);
  WARN("elbow off the coordinate file's line: " << worst_off_line(a) << " deg (degrees file), " << worst_off_line(b) << " deg (radians)");
  CHECK(worst_off_line(a) < 1e-3);
  CHECK(worst_off_line(b) < 1e-3);
  // Without the task the elbow follows the markers, far from the line.
  r = test::RunTool("msk-ik", "--setup " + d + "/InverseKinematics/arm26_Setup_InverseKinematics.xml" + base + " -o " + dir + "/c.mot");
  REQUIRE(r.exit_code == 0);
  CHECK(worst_off_line(msk::ReadStorage(dir + "/c.mot")) > 10);
  // A from_file task with no coordinate file, or a file without the coordinate: bad input, no output.
  r = test::RunTool("msk-ik", "--setup " + dir + "/no_file.xml" + base + " -o " + dir + "/d.mot");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("r_elbow_flex") && Catch::Contains("from_file") && Catch::Contains("no <coordinate_file>"));
  r = test::RunTool("msk-ik", "--setup " + dir + "/from_file.xml" + base + " --coordinates " + dir + "/shoulder_only.mot -o " + dir + "/e.mot");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("shoulder_only.mot") && Catch::Contains("no column for coordinate 'r_elbow_flex'"));
  CHECK_FALSE(test::FileExists(dir + "/d.mot"));
  CHECK_FALSE(test::FileExists(dir + "/e.mot"));
}
