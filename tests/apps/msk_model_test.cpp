// msk-model: each edit through the command line, checked on the written model.

#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/scale/thesis_arm.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {
const std::string kMobl = "models/mobl_arms/MOBL_ARMS_41.osim";
}

TEST_CASE("msk-model: lock, scale, set-mass and remove-muscles write the edited model") {
  const std::string dir = test::ScratchDir("msk_model_edits");
  const std::string m = test::ProjectPath("models/arm26/arm26.osim");
  const msk::Model original = msk::ReadOsim(m);
  auto r = test::RunTool("msk-model", "lock -m " + m + " r_elbow_flex=90 -o " + dir + "/locked.osim");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Model locked = msk::ReadOsim(dir + "/locked.osim");
  const msk::Coordinate& e = locked.coordinates[static_cast<size_t>(locked.GetCoordinate("r_elbow_flex"))];
  CHECK(e.locked);
  CHECK(e.default_value == Approx(M_PI / 2).epsilon(1e-15));

  r = test::RunTool("msk-model", "scale -m " + m + " r_humerus=1.1 --preserve-mass-distribution -o " + dir + "/scaled.osim");
  REQUIRE(r.exit_code == 0);
  const msk::Model scaled = msk::ReadOsim(dir + "/scaled.osim");
  const int h = original.GetBody("r_humerus");
  CHECK((scaled.bodies[static_cast<size_t>(h)].mass_center - 1.1 * original.bodies[static_cast<size_t>(h)].mass_center).norm() < 1e-15);
  CHECK(scaled.bodies[static_cast<size_t>(h)].mass == original.bodies[static_cast<size_t>(h)].mass);

  r = test::RunTool("msk-model", "set-mass -m " + m + " r_humerus=2:0:-0.15:0:0.01:0.002:0.01 -o " + dir + "/mass.osim");
  REQUIRE(r.exit_code == 0);
  const msk::Model with_mass = msk::ReadOsim(dir + "/mass.osim");
  const msk::Body& b = with_mass.bodies[static_cast<size_t>(h)];
  CHECK(b.mass == 2.0);
  CHECK(b.mass_center == Eigen::Vector3d(0, -0.15, 0));
  CHECK(b.inertia.diagonal() == Eigen::Vector3d(0.01, 0.002, 0.01));

  r = test::RunTool("msk-model", "remove-muscles -m " + m + " --keep BIClong,TRIlong -o " + dir + "/two.osim");
  REQUIRE(r.exit_code == 0);
  const msk::Model two = msk::ReadOsim(dir + "/two.osim");
  REQUIRE(two.muscles.size() == 2);
  CHECK(two.muscles[0].name == "TRIlong");
  CHECK(two.muscles[1].name == "BIClong");

  // Weld the elbow at 90°: one coordinate fewer, the hand's markers where the locked model has them.
  r = test::RunTool("msk-model", "weld -m " + dir + "/locked.osim r_elbow -o " + dir + "/welded.osim");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Model welded = msk::ReadOsim(dir + "/welded.osim");
  CHECK(welded.num_coordinates() == locked.num_coordinates() - 1);
  CHECK(welded.FindCoordinate("r_elbow_flex") < 0);
  msk::KinematicsWorkspace kl(locked), kw(welded);
  msk::CalcBodyPoses(locked, kl, locked.DefaultCoordinates());
  msk::CalcBodyPoses(welded, kw, welded.DefaultCoordinates());
  double worst = 0;
  for (size_t k = 0; k < locked.markers.size(); ++k)
    worst = std::max(worst, (kl.X_GB[static_cast<size_t>(locked.markers[k].body)] * locked.markers[k].location -
                             kw.X_GB[static_cast<size_t>(welded.markers[k].body)] * welded.markers[k].location).norm());
  CHECK(worst < 1e-15);

  r = test::RunTool("msk-model", "info -m " + m);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("r_elbow_flex  r_elbow  Rotational  [0, 130] deg") && Catch::Contains("TRIlong"));
}

TEST_CASE("msk-model: bad edits exit 2 naming what is wrong and write nothing") {
  const std::string dir = test::ScratchDir("msk_model_bad");
  const std::string m = test::ProjectPath("models/arm26/arm26.osim");
  auto r = test::RunTool("msk-model", "lock -m " + m + " no_such=1 -o " + dir + "/x.osim");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no_such"));
  r = test::RunTool("msk-model", "scale -m " + m + " r_humerus=1:2 -o " + dir + "/x.osim");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("one factor or three"));
  r = test::RunTool("msk-model", "convert -m " + m + " -o " + m);
  CHECK(r.exit_code == 2);
  CHECK_FALSE(test::FileExists(dir + "/x.osim"));
  CHECK(test::RunTool("msk-model", "--help").exit_code == 0);
}

TEST_CASE("msk-model thesis-arm: segment lengths, de Leva masses, five free degrees of freedom") {
  const std::string dir = test::ScratchDir("msk_model_thesis");
  const auto r = test::RunTool("msk-model", "thesis-arm -m " + test::ProjectPath(kMobl) + " --humerus 0.31 --forearm 0.27 --body-mass 75 -o " + dir + "/arm.osim");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::Model a = msk::ReadOsim(dir + "/arm.osim");
  CHECK(msk::JointCentreDistance(a, "shoulder2", "elbow") == Approx(0.31).epsilon(1e-12));
  CHECK(msk::JointCentreDistance(a, "elbow", "radiocarpal") == Approx(0.27).epsilon(1e-12));
  // de Leva 1996 (male): 2.71 %, 1.62 %, 0.61 % of body mass; everything else 1e-8.
  CHECK(a.bodies[static_cast<size_t>(a.GetBody("humerus"))].mass == Approx(0.0271 * 75));
  CHECK(a.bodies[static_cast<size_t>(a.GetBody("radius"))].mass == Approx(0.0162 * 75));
  CHECK(a.bodies[static_cast<size_t>(a.GetBody("hand"))].mass == Approx(0.0061 * 75));
  CHECK(a.bodies[static_cast<size_t>(a.GetBody("ulna"))].mass == 1e-8);
  // The humerus' mass centre 57.72 % of the way from the shoulder to the elbow.
  msk::KinematicsWorkspace ws(a);
  msk::CalcBodyPoses(a, ws, a.DefaultCoordinates());
  auto centre = [&](const char* joint, bool child) {
    for (const auto& j : a.joints)
      if (j.name == joint)
        return Eigen::Vector3d(child ? ws.X_GB[static_cast<size_t>(j.child_body)] * j.X_BM.translation() : ws.X_GB[static_cast<size_t>(j.parent_body)] * j.X_PF.translation());
    return Eigen::Vector3d(Eigen::Vector3d::Constant(NAN));
  };
  const int hum = a.GetBody("humerus");
  const Eigen::Vector3d com = ws.X_GB[static_cast<size_t>(hum)] * a.bodies[static_cast<size_t>(hum)].mass_center;
  const Eigen::Vector3d shoulder = centre("shoulder2", true), elbow = centre("elbow", false);
  CHECK((com - (shoulder + 0.5772 * (elbow - shoulder))).norm() < 1e-12);
  // Free: the shoulder's three, the elbow and wrist flexion.
  std::vector<std::string> free;
  for (int c : a.IndependentCoordinates()) free.push_back(a.coordinates[static_cast<size_t>(c)].name);
  CHECK(free == std::vector<std::string>{"elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "flexion"});
  CHECK(a.FindMuscle("PQ") < 0);  // acts on pro_sup only
  CHECK(a.FindMuscle("FDPL") >= 0);
  CHECK(a.FindMuscle("EDCL") >= 0);
}
