// OpenSim's cylinder and torus slides are left unfinished on segments that cannot get the wrap
// (path/internal/pending_slide.hpp, path/geometry_path.cpp), and a torus's segment is not even
// placed where it cannot (two searches along the segment saved): decided on lower bounds of the
// length the finished wrap adds. Checked two ways: the bound is one (random segments over a
// cylinder and a torus, every slide finished), and deferring changes no length and no node of
// any path on MoBL-ARMS 4.1, whose forearm paths wrap tori and cylinders with other wraps.

#include <catch2/catch.hpp>
#include <random>

#include "msk/io/osim_file.hpp"
#include "msk/path/geometry_path.hpp"
#include "path/internal/pending_slide.hpp"
#include "support/paths.hpp"
#include "support/random_pose.hpp"

namespace {

// |r1 − p1| + surface + |p2 − r2| of a finished wrap.
double Added(const msk::WrapSolution& s, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  return (s.r1 - p1).norm() + s.surface_length + (p2 - s.r2).norm();
}

}  // namespace

TEST_CASE("paths: a deferred slide's bound, and a torus's before its tube is placed, are at most the length the finished wrap adds") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  int wrapped = 0, slid = 0, tube_positive = 0;
  double tightest = 1e300;  // the least margin, finished − bound
  for (int i = 0; i < 4000; ++i) {
    const bool torus = i % 2 == 1;
    // Ends a few radii from the surface, on all sides (the torus: inner 0.01, outer 0.03 m).
    const Eigen::Vector3d p1 = 0.06 * Eigen::Vector3d(U(rng), U(rng), U(rng)), p2 = 0.06 * Eigen::Vector3d(U(rng), U(rng), U(rng));
    const int axis = static_cast<int>(rng() % 3), sign = static_cast<int>(rng() % 3) - 1;
    const msk::internal::PendingSlide placed = torus ? msk::internal::PlaceTorusAsOpenSim(p1, p2, 0.01, 0.03, axis, sign, false)
                                                     : msk::internal::PlaceCylinderAsOpenSim(p1, p2, 0.015, 0.2, axis, sign, true);
    const msk::WrapSolution s = msk::internal::FinishSlide(placed);
    // What the wrap functions return is the placement finished.
    const msk::WrapSolution direct =
        torus ? msk::WrapOverTorus(p1, p2, 0.01, 0.03, axis, sign, false) : msk::WrapOverCylinderAsOpenSim(p1, p2, 0.015, 0.2, axis, sign, true);
    REQUIRE(direct.status == s.status);
    REQUIRE(direct.r1 == s.r1);
    REQUIRE(direct.r2 == s.r2);
    REQUIRE(direct.surface_length == s.surface_length);
    if (s.status != msk::WrapStatus::kWrapped && s.status != msk::WrapStatus::kMandatory) continue;
    ++wrapped;
    slid += s.r1 != placed.r1 || s.r2 != placed.r2;
    const double bound = msk::internal::AddedPathAtLeast(placed);
    CHECK(bound <= Added(s, p1, p2) + 1e-12);
    tightest = std::min(tightest, Added(s, p1, p2) - bound);
    if (!torus) continue;
    // Before the tube is placed: weaker, and a bound too.
    const double before = msk::internal::TubeAddedPathAtLeast(p1, p2, 0.01, 0.03);
    CHECK(before <= bound + 1e-12);
    tube_positive += before > 0;
  }
  WARN(wrapped << " wraps, " << slid << " slid; least margin finished - bound " << tightest << " m; " << tube_positive
               << " tori bounded above zero before placement");
  CHECK(wrapped > 1000);
  CHECK(tube_positive > 100);
  CHECK(slid > 100);  // the bound is exercised where the slide moves the tangent points
}

TEST_CASE("paths: leaving losing segments' slides unfinished changes no length or node on MoBL-ARMS 4.1") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  msk::KinematicsWorkspace kin(model);
  msk::PathScratch deferred, full;
  std::vector<msk::PathScratch::Solved> record;  // an evaluation that records solves every wrap
  std::vector<msk::EllipsoidFan> record_fans;
  full.record = &record;
  full.record_fans = &record_fans;
  std::mt19937 rng(3);
  int eligible = 0;
  for (const msk::Muscle& mu : model.muscles) {
    int sliding = 0;
    for (const msk::PathWrap& w : mu.path.wraps) {
      const msk::WrapShape shape = model.wrap_objects[static_cast<size_t>(w.wrap_object)].shape;
      sliding += shape == msk::WrapShape::kCylinder || shape == msk::WrapShape::kTorus;
    }
    eligible += mu.path.wraps.size() > 1 && sliding > 0;
  }
  REQUIRE(eligible >= 10);  // the forearm's tori and cylinders on multi-wrap paths
  for (int pose = 0; pose < 60; ++pose) {
    const Eigen::VectorXd q = test::RandomPose(model, rng);
    msk::CalcBodyPoses(model, kin, q);
    for (const msk::Muscle& mu : model.muscles) {
      record.clear();
      record_fans.clear();
      const double Ld = msk::CalcPathLength(model, mu.path, kin, q, deferred, msk::PathConvention::kOpenSim);
      const double Lf = msk::CalcPathLength(model, mu.path, kin, q, full, msk::PathConvention::kOpenSim);
      REQUIRE(Ld == Lf);
      REQUIRE(deferred.nodes.size() == full.nodes.size());
      for (size_t k = 0; k < full.nodes.size(); ++k) {
        REQUIRE(deferred.nodes[k].wrap == full.nodes[k].wrap);
        REQUIRE(deferred.nodes[k].point == full.nodes[k].point);
        REQUIRE(deferred.nodes[k].p_G == full.nodes[k].p_G);
      }
    }
  }
}
