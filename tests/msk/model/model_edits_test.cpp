#include "msk/model/model_edits.hpp"

#include <catch2/catch.hpp>

#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "support/paths.hpp"

TEST_CASE("edits: locking a coordinate takes it out of the independent set at its value") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const msk::Model locked = msk::LockCoordinates(m, {{"pro_sup", 0.3}, {"r_x", 0.0}});
  CHECK(m.IndependentCoordinates().size() == 13);
  CHECK(locked.IndependentCoordinates().size() == 11);
  CHECK(locked.DefaultCoordinates()[locked.GetCoordinate("pro_sup")] == 0.3);
  CHECK_THROWS_WITH(msk::LockCoordinates(m, {{"shoulder1_r2", 0.0}}), Catch::Contains("coupler-dependent"));
  CHECK_THROWS_WITH(msk::LockCoordinates(m, {{"wrist", 0.0}}), Catch::Contains("no coordinate 'wrist'") && Catch::Contains("elbow_flexion"));
}

TEST_CASE("edits: removing muscles and replacing mass properties") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const msk::Model fewer = msk::RemoveMuscles(m, {"FDPL", "EDCL"});
  CHECK(fewer.muscles.size() == m.muscles.size() - 2);
  CHECK(fewer.FindMuscle("FDPL") < 0);
  CHECK_THROWS_WITH(msk::RemoveMuscles(m, {"NOPE"}), Catch::Contains("no muscle 'NOPE'"));
  const Eigen::Matrix3d I = Eigen::Vector3d(0.01, 0.002, 0.011).asDiagonal();
  const msk::Model heavier = msk::SetBodyMassProperties(m, "humerus", 2.5, {0.01, -0.15, 0.0}, I);
  CHECK(heavier.bodies[heavier.GetBody("humerus")].mass == 2.5);
  CHECK(heavier.bodies[heavier.GetBody("humerus")].inertia(1, 1) == 0.002);
}

TEST_CASE("edits: scaling the arm gives the measured segment lengths and moves the markers") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const double h0 = msk::SegmentLength(m, "shoulder2", "elbow");
  const double u0 = msk::SegmentLength(m, "elbow", "radioulnar");
  const msk::Model s = msk::ScaleArm(m, 1.1 * h0, 0.9 * u0);
  CHECK(msk::SegmentLength(s, "shoulder2", "elbow") == Approx(1.1 * h0).epsilon(1e-14));
  CHECK(msk::SegmentLength(s, "elbow", "radioulnar") == Approx(0.9 * u0).epsilon(1e-14));
  const int bicep = m.GetMarker("R.Bicep");
  CHECK(s.markers[bicep].location.isApprox(1.1 * m.markers[bicep].location, 1e-14));
  const int radius_marker = m.GetMarker("R.Radius");
  CHECK(s.markers[radius_marker].location.isApprox(0.9 * m.markers[radius_marker].location, 1e-14));
  // The hand moves: the elbow-to-marker geometry changed, the shoulder did not.
  msk::KinematicsWorkspace a(m), b(s);
  msk::CalcBodyPoses(m, a, m.DefaultCoordinates());
  msk::CalcBodyPoses(s, b, s.DefaultCoordinates());
  const int humerus = m.GetBody("humerus"), ulna = m.GetBody("ulna");
  CHECK(a.X_GB[humerus].translation().isApprox(b.X_GB[humerus].translation(), 1e-14));
  const double upper0 = (a.X_GB[ulna].translation() - a.X_GB[humerus].translation()).norm();
  const double upper1 = (b.X_GB[ulna].translation() - b.X_GB[humerus].translation()).norm();
  CHECK(upper1 == Approx(1.1 * upper0).epsilon(1e-12));
}
