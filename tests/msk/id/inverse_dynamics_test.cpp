// Inverse dynamics against OpenSim 4.6 (MoBL-ARMS with the hand load, muscles excluded,
// coordinate limit forces kept) and against the arm26 tutorial (6 Hz filter), and analytic
// checks of the pieces.

#include "msk/id/inverse_dynamics.hpp"

#include <catch2/catch.hpp>

#include "msk/id/coordinate_smoothing.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

// τ for every frame of a motion, as msk-id computes it.
Eigen::MatrixXd Run(const msk::Model& model, const msk::Table& motion, double cutoff, const msk::ExternalLoadSet& loads, bool limits = true) {
  const Eigen::MatrixXd Q = msk::CoordinatesFromTable(model, motion);
  const msk::SmoothedCoordinates s = msk::SmoothCoordinates(motion.time, Q.transpose(), cutoff);
  msk::InverseDynamicsOptions o;
  o.coordinate_limit_forces = limits;
  msk::InverseDynamics id(model, o);
  Eigen::MatrixXd T(motion.num_frames(), model.num_coordinates());
  std::vector<msk::AppliedLoad> applied;
  Eigen::VectorXd tau(model.num_coordinates());
  for (int k = 0; k < motion.num_frames(); ++k) {
    id.UpdateKinematics(s.q.row(k).transpose());
    if (!loads.empty()) loads.At(motion.time[k], id.kinematics(), applied);
    id.Calc(s.q.row(k).transpose(), s.u.row(k).transpose(), s.udot.row(k).transpose(), applied, tau);
    T.row(k) = tau.transpose();
  }
  return T;
}

}  // namespace

TEST_CASE("id: MoBL-ARMS with the hand load equals OpenSim's ID_exclude_muscles for all 26 coordinates") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const std::string R = test::ReferencePath("reference/opensim-4.6/mobl");
  const msk::ExternalLoads spec = msk::ReadExternalLoads(R + "/inputs/hand_load_ExternalLoads.xml");
  const std::string data = msk::ResolveExternalLoadsData(R + "/inputs/hand_load_ExternalLoads.xml", spec);
  const msk::ExternalLoadSet loads(model, spec, msk::ReadStorage(data), data);
  const Eigen::MatrixXd T = Run(model, msk::ReadStorage(R + "/synthetic_motion.mot"), -1, loads);
  const msk::Table ref = msk::ReadStorage(R + "/ID_exclude_muscles/mobl_id.sto");
  REQUIRE(ref.num_frames() == T.rows());
  REQUIRE(ref.num_columns() == 26);
  double worst_fraction = 0;
  for (int c = 0; c < model.num_coordinates(); ++c) {
    const std::string label = msk::GeneralizedForceLabel(model, c);
    const int rc = ref.GetColumn(label);
    const Eigen::VectorXd r = ref.values.col(rc);
    const double range = r.maxCoeff() - r.minCoeff(), tol = std::max(0.01 * range, 0.05);
    const double d = (T.col(c) - r).cwiseAbs().maxCoeff();
    worst_fraction = test::Worst(worst_fraction, d / tol);
    INFO(label << ": worst " << d << " (tolerance " << tol << ")");
    CHECK(d < tol);
  }
  INFO("worst difference as a fraction of its tolerance: " << worst_fraction);
  CHECK(worst_fraction < 1e-4);  // OpenSim's file has 8 decimals: we agree to its print precision
}

TEST_CASE("id: without the model's forces it equals OpenSim's ID_exclude_all_model_forces, the limit forces matter") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const std::string R = test::ReferencePath("reference/opensim-4.6/mobl");
  const msk::ExternalLoads spec = msk::ReadExternalLoads(R + "/inputs/hand_load_ExternalLoads.xml");
  const std::string data = msk::ResolveExternalLoadsData(R + "/inputs/hand_load_ExternalLoads.xml", spec);
  const msk::ExternalLoadSet loads(model, spec, msk::ReadStorage(data), data);
  const Eigen::MatrixXd T = Run(model, msk::ReadStorage(R + "/synthetic_motion.mot"), -1, loads, false);
  const msk::Table ref = msk::ReadStorage(R + "/ID_exclude_all_model_forces/mobl_id.sto");
  double worst = 0;
  for (int c = 0; c < model.num_coordinates(); ++c)
    worst = test::Worst(worst, (T.col(c) - ref.values.col(ref.GetColumn(msk::GeneralizedForceLabel(model, c)))).cwiseAbs().maxCoeff());
  INFO("worst " << worst << " N m");
  CHECK(worst < 1e-5);
  // shoulder_elv_damping: 0.001745 N m per deg/s of viscous damping everywhere (its limits are
  // both 190°), so the two results differ by 0.1 N m s/rad times the speed.
  const int c = model.GetCoordinate("shoulder_elv");
  const Eigen::MatrixXd with = Run(model, msk::ReadStorage(R + "/synthetic_motion.mot"), -1, loads, true);
  CHECK((with.col(c) - T.col(c)).cwiseAbs().maxCoeff() > 0.1);
}

TEST_CASE("id: arm26 tutorial with the 6 Hz filter equals OpenSim's FilteredResults, unfiltered its UnfilteredResults") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/arm26/arm26.osim"));
  const std::string D = test::ReferencePath("data/arm26_tutorial");
  const msk::Table motion = msk::ReadStorage(D + "/InverseKinematics/arm26_InverseKinematics.mot");
  for (const auto& [cutoff, folder] : std::vector<std::pair<double, std::string>>{{6.0, "FilteredResults"}, {-1.0, "UnfilteredResults"}}) {
    const Eigen::MatrixXd T = Run(model, motion, cutoff, msk::ExternalLoadSet());
    const msk::Table ref = msk::ReadStorage(D + "/InverseDynamics/" + folder + "/arm26_InverseDynamics.sto");
    double worst = 0;
    for (const std::string c : {"r_shoulder_elev", "r_elbow_flex"})
      worst = test::Worst(worst, (T.col(model.GetCoordinate(c)) - ref.values.col(ref.GetColumn(c + "_moment"))).cwiseAbs().maxCoeff());
    INFO(folder << ": worst " << worst << " N m");
    CHECK(worst < 0.05);
    CHECK(worst < 1e-4);  // measured 7e-6 filtered, 5e-9 unfiltered
  }
}

TEST_CASE("coordinate limit force: zero inside the limits, a spring beyond, damping scaled by the transition") {
  msk::CoordinateLimitForce f;
  f.q_upper = 1.0;
  f.q_lower = -1.0;
  f.k_upper = 100;
  f.k_lower = 50;
  f.damping = 2;
  f.transition = 0.1;
  CHECK(f.Force(0.5, 3.0) == 0);
  CHECK(f.Force(1.5, 0.0) == Approx(-100 * 0.5));
  CHECK(f.Force(-1.5, 0.0) == Approx(50 * 0.5));
  CHECK(f.Force(1.5, 3.0) == Approx(-50 - 2 * 3.0));
  // Halfway through the transition the quintic step is 1/2.
  CHECK(f.Force(1.05, 0.0) == Approx(-0.5 * 100 * 0.05));
  CHECK(f.Force(1.05, 1.0) == Approx(-0.5 * 100 * 0.05 - 0.5 * 2));
}
