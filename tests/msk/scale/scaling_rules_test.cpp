// The scaling rules on cases with known answers: a cylinder's inertia under non-uniform factors,
// OpenSim's frame-range rule, the marker placer recovering a known pose and marker offsets, and
// the marker-set merge order.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "msk/core/error.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/scale_setup_file.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/scale/marker_placement.hpp"
#include "msk/scale/measurement.hpp"
#include "msk/scale/model_scaling.hpp"
#include "support/paths.hpp"

TEST_CASE("ScaleInertia: uniform factors scale by s^2 (and the mass), unequal ones through the equivalent cylinder") {
  // A solid cylinder along y: I_yy = m r^2 / 2, I_xx = I_zz = m (L^2/12 + r^2/4).
  const double m = 2.0, r = 0.05, L = 0.3;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  I(1, 1) = 0.5 * m * r * r;
  I(0, 0) = I(2, 2) = m * (L * L / 12 + r * r / 4);
  const Eigen::Matrix3d uniform = msk::ScaleInertia(I, m, Eigen::Vector3d::Constant(1.1), 1.331);
  CHECK((uniform - I * 1.331 * 1.21).cwiseAbs().maxCoeff() < 1e-15);
  // Radius scaled by 0.9 (x and z), length by 1.2 (y), mass preserved: the cylinder's own formula.
  const Eigen::Matrix3d s = msk::ScaleInertia(I, m, Eigen::Vector3d(0.9, 1.2, 0.9), 1.0);
  const double r2 = 0.9 * r, L2 = 1.2 * L;
  CHECK(s(1, 1) == Approx(0.5 * m * r2 * r2).epsilon(1e-13));
  CHECK(s(0, 0) == Approx(m * (L2 * L2 / 12 + r2 * r2 / 4)).epsilon(1e-13));
  CHECK(s(2, 2) == Approx(s(0, 0)).epsilon(1e-15));
  CHECK(msk::ScaleInertia(I, 0.0, Eigen::Vector3d(1, 2, 3), 6.0).isZero());  // no mass, no inertia
}

TEST_CASE("MarkerFrameRange: from the last frame at or before the start to the first at or after the end") {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);  // 0, 0.1, ..., 1
  CHECK(msk::MarkerFrameRange(t, 0.25, 0.55) == std::pair<int, int>{2, 6});
  CHECK(msk::MarkerFrameRange(t, 0.2, 0.2) == std::pair<int, int>{2, 2});
  CHECK(msk::MarkerFrameRange(t, -1, 5) == std::pair<int, int>{0, 10});
  CHECK_THROWS_AS(msk::MarkerFrameRange(t, 0.5, 0.4), std::invalid_argument);
}

TEST_CASE("PlaceMarkers: recovers a known pose and moves the unfixed markers to where the trial has them") {
  const msk::Model model = msk::ReadOsim(test::ReferencePath("reference/opensim-models/gait10dof18musc/subject01.osim"));
  // Truth: a pose inside every range, and the unfixed markers displaced on their bodies.
  Eigen::VectorXd q_true = model.DefaultCoordinates();
  for (int i = 0; i < model.num_coordinates(); ++i) {
    const msk::Coordinate& c = model.coordinates[static_cast<size_t>(i)];
    if (c.coupler < 0 && !c.locked && c.range_max > c.range_min) q_true[i] = c.range_min + (0.35 + 0.03 * (i % 5)) * (c.range_max - c.range_min);
  }
  msk::ApplyCouplers(model, q_true);
  msk::Model truth = model;
  std::vector<msk::PlacementMarkerTask> tasks;
  int moved = 0;
  for (size_t k = 0; k < truth.markers.size(); ++k) {
    msk::Marker& mk = truth.markers[k];
    if (k % 3 == 0) {  // to be placed: displaced in the truth, left out of the fit
      mk.location += Eigen::Vector3d(0.01, -0.02, 0.015);
      tasks.push_back({mk.name, 0.0});
      ++moved;
    } else {
      tasks.push_back({mk.name, 1.0});
    }
  }
  msk::Model generic = model;
  for (size_t k = 0; k < generic.markers.size(); ++k) generic.markers[k].fixed = k % 3 != 0;
  // A static trial of 5 frames; one marker missing in one frame.
  msk::KinematicsWorkspace ws(truth);
  msk::CalcBodyPoses(truth, ws, q_true);
  msk::MarkerSamples trial;
  for (const auto& m : truth.markers) trial.names.push_back(m.name);
  trial.time = Eigen::VectorXd::LinSpaced(5, 0.0, 0.4);
  trial.positions.resize(5, 3 * static_cast<Eigen::Index>(truth.markers.size()));
  for (int f = 0; f < 5; ++f)
    for (size_t k = 0; k < truth.markers.size(); ++k)
      trial.positions.block<1, 3>(f, 3 * static_cast<Eigen::Index>(k)) = (ws.X_GB[static_cast<size_t>(truth.markers[k].body)] * truth.markers[k].location).transpose();
  trial.positions.block<1, 3>(2, 0).setConstant(std::numeric_limits<double>::quiet_NaN());  // marker 0 (to be moved) missing once
  msk::MarkerPlacementOptions o;
  o.start = 0;
  o.end = 0.4;
  const msk::MarkerPlacement p = msk::PlaceMarkers(generic, trial, tasks, {}, o);
  CHECK(p.fit.status == msk::Status::kOk);
  CHECK(p.fit.rms_error < 1e-9);
  double dq = 0;
  for (int i = 0; i < model.num_coordinates(); ++i) dq = std::max(dq, std::abs(p.q[i] - q_true[i]));
  CHECK(dq < 1e-7);
  double placed = 0;
  for (size_t k = 0; k < truth.markers.size(); ++k) {
    const Eigen::Vector3d expected = generic.markers[k].fixed ? generic.markers[k].location : truth.markers[k].location;
    placed = std::max(placed, (p.model.markers[k].location - expected).norm());
  }
  CHECK(moved > 5);
  CHECK(placed < 1e-7);
  // A marker that moves more than max_marker_movement over the averaged frames is noted.
  CHECK(p.notes.empty());
  msk::MarkerSamples moving = trial;
  moving.positions(4, 4) += 0.003;  // marker 1, x, last frame: 3 mm
  o.max_marker_movement = 0.002;
  const msk::MarkerPlacement noted = msk::PlaceMarkers(generic, moving, tasks, {}, o);
  REQUIRE(noted.notes.size() == 1);
  CHECK_THAT(noted.notes[0], Catch::Contains("'" + truth.markers[1].name + "' moves 3.0"));
  // An empty time range is refused.
  o.end = 0;
  CHECK_THROWS_AS(msk::PlaceMarkers(generic, trial, tasks, {}, o), std::invalid_argument);
}

TEST_CASE("UpdateMarkerSet: a marker of the same name is replaced and the file's markers follow the model's others") {
  msk::Model m = msk::ReadOsim(test::ReferencePath("models/arm26/arm26.osim"));
  const std::string first = m.markers.front().name, second = m.markers[1].name;
  const std::string dir = test::ScratchDir("marker_set_merge");
  test::WriteText(dir + "/set.xml",
                  "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<MarkerSet><objects>\n"
                  "<Marker name=\"" + first + "\"><body>r_humerus</body><location>0.1 0.2 0.3</location><fixed>true</fixed></Marker>\n"
                  "<Marker name=\"NEW\"><body>r_ulna_radius_hand</body><location>0 -0.1 0</location></Marker>\n"
                  "</objects></MarkerSet>\n</OpenSimDocument>\n");
  const size_t before = m.markers.size();
  msk::UpdateMarkerSet(m, dir + "/set.xml");
  REQUIRE(m.markers.size() == before + 1);
  CHECK(m.markers.front().name == second);
  CHECK(m.markers[m.markers.size() - 2].name == first);
  CHECK(m.markers[m.markers.size() - 2].location == Eigen::Vector3d(0.1, 0.2, 0.3));
  CHECK(m.markers[m.markers.size() - 2].fixed);
  CHECK(m.markers.back().name == "NEW");
  test::WriteText(dir + "/bad.xml",
                  "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<MarkerSet><objects>\n"
                  "<Marker name=\"X\"><body>no_such_body</body><location>0 0 0</location></Marker>\n"
                  "</objects></MarkerSet>\n</OpenSimDocument>\n");
  try {
    msk::UpdateMarkerSet(m, dir + "/bad.xml");
    FAIL("expected a ParseError");
  } catch (const msk::ParseError& e) {
    CHECK(e.line() == 4);
    CHECK_THAT(e.what(), Catch::Contains("no_such_body"));
  }
}
