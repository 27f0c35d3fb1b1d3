#include "msk/so/actuator_generalized_force.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"

TEST_CASE("actuator generalized force: coordinate, point and torque actuators against the planar model's geometry") {
  // gait10dof18musc with OpenSim's reserve set: FX, FY at (−0.034, 0, 0) in the pelvis along
  // ground x, y; MZ a torque about ground z between pelvis and ground; the rest CoordinateActuators.
  const msk::Model m = msk::ReadOsim(test::ReferencePath("reference/opensim-models/gait10dof18musc/osim46/subject01_with_reserves.osim"));
  const std::vector<int> ind = m.IndependentCoordinates();
  msk::ActuatorForceWorkspace ws(m, ind);
  Eigen::VectorXd q = m.DefaultCoordinates(), g(static_cast<Eigen::Index>(ind.size()));
  const double tilt = 0.3;
  q[m.GetCoordinate("pelvis_tilt")] = tilt;
  q[m.GetCoordinate("hip_flexion_r")] = 0.5;
  msk::UpdateActuatorKinematics(m, q, ws);
  auto column = [&](const std::string& name) {
    for (const auto& a : m.actuators)
      if (a.name == name) {
        msk::CalcActuatorGeneralizedForce(a, ws, g);
        return g;
      }
    FAIL("no actuator " << name);
    return g;
  };
  auto at = [&](const std::string& coord) { return static_cast<Eigen::Index>(std::find(ind.begin(), ind.end(), m.GetCoordinate(coord)) - ind.begin()); };
  // The pelvis point r = R(tilt)(−0.034, 0, 0) moves by z × r per unit tilt: (0.034 sin t, −0.034 cos t).
  const Eigen::VectorXd fx = column("FX");
  CHECK(fx[at("pelvis_tx")] == Approx(1).margin(1e-12));
  CHECK(fx[at("pelvis_ty")] == Approx(0).margin(1e-12));
  CHECK(fx[at("pelvis_tilt")] == Approx(0.034 * std::sin(tilt)).margin(1e-12));
  CHECK(fx[at("hip_flexion_r")] == Approx(0).margin(1e-12));  // the pelvis does not move with the hip
  const Eigen::VectorXd fy = column("FY");
  CHECK(fy[at("pelvis_ty")] == Approx(1).margin(1e-12));
  CHECK(fy[at("pelvis_tilt")] == Approx(-0.034 * std::cos(tilt)).margin(1e-12));
  const Eigen::VectorXd mz = column("MZ");
  CHECK(mz[at("pelvis_tilt")] == Approx(1).margin(1e-12));
  CHECK(mz.cwiseAbs().sum() == Approx(1).margin(1e-12));
  const Eigen::VectorXd knee = column("knee_angle_r_reserve");
  CHECK(knee[at("knee_angle_r")] == 1);
  CHECK(knee.cwiseAbs().sum() == 1);
}
