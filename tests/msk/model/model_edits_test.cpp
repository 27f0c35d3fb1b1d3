#include "msk/model/model_edits.hpp"

#include <catch2/catch.hpp>

#include "msk/id/inverse_dynamics.hpp"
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

TEST_CASE("edits: MoBL-ARMS's placeholder bodies get the thesis' 1e-8 mass properties, and elv_angle's inertia drops by 2 kg m^2") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const std::vector<std::string> expected = {"thorax", "clavphant", "scapphant", "humphant", "humphant1", "proximal_row"};
  CHECK(msk::PlaceholderBodies(m) == expected);
  const msk::Model e = msk::SetPlaceholderMassProperties(m, 1e-8);
  for (const auto& name : expected) {
    const msk::Body& b = e.bodies[e.GetBody(name)];
    CHECK(b.mass == 1e-8);
    CHECK(b.inertia.isApprox(1e-8 * Eigen::Matrix3d::Identity()));
  }
  CHECK(e.bodies[e.GetBody("humerus")].mass == m.bodies[m.GetBody("humerus")].mass);
  // The diagonal of the mass matrix for elv_angle: τ(q̈ = e) − τ(q̈ = 0) at rest. humphant turns
  // with elv_angle, so the placeholders' inertia is in the as-given model and gone after the edit.
  auto inertia_about = [](const msk::Model& model, const std::string& coordinate) {
    msk::InverseDynamics id(model);
    const Eigen::VectorXd q = model.DefaultCoordinates(), u = Eigen::VectorXd::Zero(model.num_coordinates());
    Eigen::VectorXd a = u, tau0(model.num_coordinates()), tau1(model.num_coordinates());
    id.UpdateKinematics(q);
    id.Calc(q, u, a, {}, tau0);
    a[model.GetCoordinate(coordinate)] = 1;
    id.Calc(q, u, a, {}, tau1);
    return tau1[model.GetCoordinate(coordinate)] - tau0[model.GetCoordinate(coordinate)];
  };
  const double before = inertia_about(m, "elv_angle"), after = inertia_about(e, "elv_angle");
  INFO("elv_angle inertia: as given " << before << " kg m^2, edited " << after << " kg m^2");
  // humphant and humphant1 both turn with elv_angle: 1 kg·m² each about any axis.
  CHECK(before - after == Approx(2.0).margin(1e-3));
  CHECK(after > 0.05);  // the humerus, forearm and hand are still there
  CHECK(after < 0.3);
  CHECK_THROWS(msk::SetPlaceholderMassProperties(m, -1));
}
