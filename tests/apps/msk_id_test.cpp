#include <catch2/catch.hpp>

#include <cmath>

#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"
#include "support/worst.hpp"

TEST_CASE("msk-id: the arm26 tutorial setup with its 6 Hz filter reproduces OpenSim's FilteredResults") {
  const std::string dir = test::ScratchDir("msk_id_arm26");
  const std::string d = test::ReferencePath("data/arm26_tutorial");
  const auto r = test::RunTool("msk-id", "--setup " + d + "/InverseDynamics/arm26_Setup_InverseDynamics.xml --model " +
                                             test::ProjectPath("models/arm26/arm26.osim") + " --coordinates " + d +
                                             "/InverseKinematics/arm26_InverseKinematics.mot -o " + dir + "/id.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("low-passed at 6"));
  const msk::Table ours = msk::ReadStorage(dir + "/id.sto"), ref = msk::ReadStorage(d + "/InverseDynamics/FilteredResults/arm26_InverseDynamics.sto");
  REQUIRE(ours.num_frames() == ref.num_frames());
  double worst = 0;
  for (const std::string c : {"r_shoulder_elev_moment", "r_elbow_flex_moment"})
    worst = test::Worst(worst, (ours.values.col(ours.GetColumn(c)) - ref.values.col(ref.GetColumn(c))).cwiseAbs().maxCoeff());
  INFO("worst " << worst << " N m");
  CHECK(worst < 0.05);
}

TEST_CASE("msk-id: the phri-robot hand load drives the MoBL-ARMS hand, and bad inputs are clear errors") {
  const std::string dir = test::ScratchDir("msk_id_bad");
  const std::string R = test::ReferencePath("reference/opensim-4.6/mobl");
  const std::string model = test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim");
  auto r = test::RunTool("msk-id", "--model " + model + " --coordinates " + R + "/synthetic_motion.mot --external-loads " + R +
                                       "/inputs/hand_load_ExternalLoads.xml -o " + dir + "/id.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("Ligament force(s) in the model are not applied"));
  const msk::Table ref = msk::ReadStorage(R + "/ID_exclude_muscles/mobl_id.sto"), ours = msk::ReadStorage(dir + "/id.sto");
  CHECK((ours.values.col(ours.GetColumn("elbow_flexion_moment")) - ref.values.col(ref.GetColumn("elbow_flexion_moment"))).cwiseAbs().maxCoeff() < 1e-5);
  // A load on a body the model does not have.
  std::string xml = test::ReadText(R + "/inputs/hand_load_ExternalLoads.xml");
  xml.replace(xml.find("<applied_to_body>hand"), 21, "<applied_to_body>handle");
  test::WriteText(dir + "/loads.xml", xml);
  test::WriteText(dir + "/hand_load.mot", test::ReadText(R + "/inputs/hand_load.mot"));
  r = test::RunTool("msk-id", "--model " + model + " --coordinates " + R + "/synthetic_motion.mot --external-loads " + dir + "/loads.xml -o " + dir + "/bad.sto");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no body 'handle'"));
  r = test::RunTool("msk-id", "--model " + model + " --coordinates " + R + "/synthetic_motion.mot --time-range 7 8 -o " + dir + "/bad.sto");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("synthetic_motion.mot") && Catch::Contains("outside"));
  CHECK_FALSE(test::FileExists(dir + "/bad.sto"));
}

TEST_CASE("msk-id: forces_to_exclude by name and group, unknown names refused, forces not applied named once") {
  const std::string dir = test::ScratchDir("msk_id_exclude");
  const std::string R = test::ReferencePath("reference/opensim-4.6/mobl");
  const std::string model = test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim");
  const std::string base = "--model " + model + " --coordinates " + R + "/synthetic_motion.mot";
  auto r = test::RunTool("msk-id", base + " -o " + dir + "/all.sto");
  REQUIRE(r.exit_code == 0);
  // Leaving out the shoulder_elv damping and ligaments changes shoulder_elv's moment and no other.
  r = test::RunTool("msk-id", base + " --exclude-forces Muscles,shoulder_elv_ligaments,shoulder_elv_damping -o " + dir + "/some.sto");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Table all = msk::ReadStorage(dir + "/all.sto"), some = msk::ReadStorage(dir + "/some.sto");
  const Eigen::MatrixXd d = (all.values - some.values).cwiseAbs();
  CHECK(d.col(all.GetColumn("shoulder_elv_moment")).maxCoeff() > 1e-6);
  double others = 0;
  for (int c = 0; c < all.num_columns(); ++c)
    if (c != all.GetColumn("shoulder_elv_moment")) others = test::Worst(others, d.col(c).maxCoeff());
  CHECK(others == 0);
  // "All" leaves out every model force: the ID without any CoordinateLimitForce.
  r = test::RunTool("msk-id", base + " --external-loads " + R + "/inputs/hand_load_ExternalLoads.xml --exclude-forces All -o " + dir + "/none.sto");
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("not applied") == std::string::npos);  // nothing of the model's is meant to be
  const msk::Table none = msk::ReadStorage(dir + "/none.sto"), ref = msk::ReadStorage(R + "/ID_exclude_all_model_forces/mobl_id.sto");
  CHECK((none.values.col(none.GetColumn("elbow_flexion_moment")) - ref.values.col(ref.GetColumn("elbow_flexion_moment"))).cwiseAbs().maxCoeff() < 1e-5);
  // A list without Muscles: the muscles OpenSim would apply are named, once.
  r = test::RunTool("msk-id", base + " --exclude-forces Actuators -o " + dir + "/act.sto");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("50 muscle(s) are not applied"));
  r = test::RunTool("msk-id", base + " --exclude-forces Muscles,no_such_force -o " + dir + "/bad.sto");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no force or force group 'no_such_force'"));
  CHECK_FALSE(test::FileExists(dir + "/bad.sto"));
}

TEST_CASE("msk-id --exact-coupled-rotations changes Rajagopal 2016's swinging right leg only, where OpenSim's velocity terms are not exact") {
  const std::string dir = test::ScratchDir("msk_id_coupled");
  const std::string model_path = test::ReferencePath("reference/opensim-models/rajagopal2016/Rajagopal2016.osim");
  const msk::Model model = msk::ReadOsim(model_path);
  // 1 s at 100 Hz: the right knee swings (its three rotations all follow knee_angle_r), the rest holds.
  const int n = 101, knee = model.GetCoordinate("knee_angle_r");
  Eigen::VectorXd t(n);
  Eigen::MatrixXd Q(model.num_coordinates(), n);
  for (int k = 0; k < n; ++k) {
    t[k] = 0.01 * k;
    Q.col(k) = model.DefaultCoordinates();
    Q(knee, k) = 0.8 + 0.6 * std::sin(2 * M_PI * t[k]);
  }
  msk::WriteStorage(dir + "/knee.mot", msk::TableFromCoordinates(model, t, Q, true));
  for (const char* flag : {"", " --exact-coupled-rotations"}) {
    const auto r = test::RunTool("msk-id", "--model " + model_path + " --coordinates " + dir + "/knee.mot -o " + dir + "/id" +
                                               (*flag ? "_exact" : "") + ".sto" + flag);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  }
  const msk::Table opensim = msk::ReadStorage(dir + "/id.sto"), exact = msk::ReadStorage(dir + "/id_exact.sto");
  auto diff = [&](const std::string& c) { return (exact.values.col(exact.GetColumn(c)) - opensim.values.col(opensim.GetColumn(c))).cwiseAbs().maxCoeff(); };
  INFO("knee " << diff("knee_angle_r_moment") << " N m, hip " << diff("hip_flexion_r_moment") << " N m");
  // The tibia's angular acceleration differs (knee speed up to 3.8 rad/s), so every moment from
  // the ankle to the pelvis on the right does; the left leg, whose motion is prescribed and still, does not.
  CHECK(diff("knee_angle_r_moment") > 1e-3);
  CHECK(diff("ankle_angle_r_moment") > 1e-4);
  CHECK(diff("knee_angle_l_moment") < 1e-12);
  CHECK(diff("hip_flexion_l_moment") < 1e-12);
}
