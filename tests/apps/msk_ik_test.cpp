// msk-ik on the arm26 tutorial against OpenSim's own IK result, and its error handling.

#include <catch2/catch.hpp>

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
