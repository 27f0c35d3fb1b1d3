#include "msk/model/kinematics.hpp"

#include <Simbody.h>

#include <catch2/catch.hpp>
#include <random>

#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"
#include "simbody_reference/simbody_system.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {
const msk::Model& Mobl() {
  static const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  return model;
}
}  // namespace

TEST_CASE("kinematics: MoBL-ARMS markers along the synthetic motion equal OpenSim 4.6") {
  const msk::Model& model = Mobl();
  const msk::Table motion = msk::ReadStorage(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot"));
  const msk::MarkerTable ref = msk::ReadTrc(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_markers.trc"));
  REQUIRE(ref.units == msk::LengthUnit::kMillimetre);
  REQUIRE(ref.num_frames() == motion.num_frames());
  const Eigen::MatrixXd q = msk::CoordinatesFromTable(model, motion);
  msk::KinematicsWorkspace ws(model);
  Eigen::Matrix3Xd p(3, model.markers.size());
  double worst = 0;
  for (int f = 0; f < motion.num_frames(); ++f) {
    msk::CalcBodyPoses(model, ws, q.col(f));
    msk::CalcMarkerPositions(model, ws, p);
    for (int k = 0; k < ref.num_markers(); ++k) {
      const int m = model.GetMarker(ref.marker_names[k]);
      worst = test::Worst(worst, (p.col(m) * 1e3 - ref.position(f, k)).cwiseAbs().maxCoeff());
    }
  }
  INFO("worst marker coordinate difference " << worst << " mm");
  // synthetic_markers.trc (OpenSim 4.6 FK); the bound is 0.01 mm.
  CHECK(worst < 0.01);
}

TEST_CASE("kinematics: dependent coordinates from the couplers equal those OpenSim wrote") {
  const msk::Model& model = Mobl();
  const msk::Table motion = msk::ReadStorage(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion_radians.mot"));
  REQUIRE_FALSE(motion.in_degrees);
  const Eigen::MatrixXd q = msk::CoordinatesFromTable(model, motion);
  double worst = 0;
  int checked = 0;
  for (const auto& c : model.couplers) {
    const int col = motion.GetColumn(model.coordinates[c.dependent].name);
    worst = test::Worst(worst, (q.row(c.dependent).transpose() - motion.values.col(col)).cwiseAbs().maxCoeff());
    ++checked;
  }
  CHECK(checked == 13);
  INFO("worst dependent-coordinate difference " << worst << " rad");
  CHECK(worst < 1e-6);  // the bound; the file is printed with 8 decimals
}

TEST_CASE("kinematics: degree files follow OpenSim's rule (Coupled coordinates stay in radians)") {
  const msk::Model& model = Mobl();
  const msk::Table deg = msk::ReadStorage(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot"));
  const msk::Table rad = msk::ReadStorage(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion_radians.mot"));
  REQUIRE(deg.in_degrees);
  const Eigen::MatrixXd qd = msk::CoordinatesFromTable(model, deg), qr = msk::CoordinatesFromTable(model, rad);
  CHECK((qd - qr).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(model.coordinates[model.GetCoordinate("flexion")].motion_type == msk::MotionType::kCoupled);
  // Writing in degrees and reading back is the identity.
  const msk::Table out = msk::TableFromCoordinates(model, rad.time, qr, true);
  CHECK(out.values(5, out.GetColumn("flexion")) == Approx(qr(model.GetCoordinate("flexion"), 5)));
  CHECK((msk::CoordinatesFromTable(model, out) - qr).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("kinematics: the Simbody system's body poses equal the model's kinematics") {
  const msk::Model& model = Mobl();
  const msk::SimbodySystem sys(model);
  SimTK::State state = sys.default_state();
  msk::KinematicsWorkspace ws(model);
  Eigen::VectorXd q = model.DefaultCoordinates();
  const std::vector<std::pair<std::string, double>> pose{{"elv_angle", 0.4},     {"shoulder_elv", 1.2},
                                                         {"shoulder_rot", -0.3}, {"elbow_flexion", 1.1},
                                                         {"pro_sup", 0.5},       {"deviation", 0.2},
                                                         {"flexion", -0.6},      {"r_y", -1.2}};
  for (const auto& [name, v] : pose) q[model.GetCoordinate(name)] = v;
  msk::ApplyCouplers(model, q);
  sys.SetState(state, q, Eigen::VectorXd());
  msk::CalcBodyPoses(model, ws, q);
  double worst_p = 0, worst_R = 0;
  for (int b = 1; b < model.num_bodies(); ++b) {
    const SimTK::Transform X = sys.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(sys.mobilized_body(b))).getBodyTransform(state);
    for (int r = 0; r < 3; ++r) {
      worst_p = test::Worst(worst_p, std::abs(X.p()[r] - ws.X_GB[b].translation()[r]));
      for (int c = 0; c < 3; ++c) worst_R = test::Worst(worst_R, std::abs(X.R()[r][c] - ws.X_GB[b].linear()(r, c)));
    }
  }
  CHECK(worst_p < 1e-12);
  CHECK(worst_R < 1e-12);
  // The couplers hold: Simbody's position constraint errors vanish at q from ApplyCouplers.
  CHECK(state.getQErr().normInf() < 1e-12);
  CHECK(state.getNQErr() >= 13);
}

TEST_CASE("kinematics: body poses about a nearby pose equal CalcBodyPoses to the last bit, after a step in any one coordinate or many") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  msk::KinematicsWorkspace near(model), full(model), stepped(model);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(-1, 1);
  int bodies_kept = 0, bodies = 0;
  for (int pose = 0; pose < 20; ++pose) {
    Eigen::VectorXd q = model.DefaultCoordinates();
    for (int c = 0; c < model.num_coordinates(); ++c) q[c] += 0.5 * U(rng);
    msk::ApplyCouplers(model, q);
    msk::CalcBodyPoses(model, near, q);
    for (int c = -1; c < model.num_coordinates(); ++c) {
      Eigen::VectorXd qs = q;
      if (c >= 0) qs[c] += 1e-6;  // a moment arm's step
      else
        for (int k = 0; k < model.num_coordinates(); ++k) qs[k] += 1e-3 * U(rng);  // everything moved
      msk::ApplyCouplers(model, qs);
      msk::CalcBodyPoses(model, full, qs);
      msk::CalcBodyPosesNear(model, stepped, qs, near.X_GB, q);
      for (size_t b = 0; b < full.X_GB.size(); ++b) {
        REQUIRE(stepped.X_GB[b].matrix() == full.X_GB[b].matrix());
        bodies_kept += stepped.X_GB[b].matrix() == near.X_GB[b].matrix();
        ++bodies;
      }
    }
  }
  // Most steps leave most bodies where they were (the wrist's coordinates move only the hand).
  CHECK(bodies_kept > bodies / 3);
}
