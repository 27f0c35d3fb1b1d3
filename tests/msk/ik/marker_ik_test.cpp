// Marker IK against OpenSim 4.6 and by round trip on MoBL-ARMS (noise-free and noisy markers).

#include "msk/ik/marker_ik.hpp"

#include <catch2/catch.hpp>
#include <functional>
#include <random>
#include <thread>

#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const char* kArm[7] = {"elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion"};

struct Trial {
  msk::Model model;
  msk::MarkerTable trc;
  Eigen::MatrixXd truth;  // nq x frames
};

const Trial& Mobl() {
  static const Trial t = [] {
    Trial x{msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim")),
            msk::ReadTrc(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_markers.trc")), {}};
    x.trc.ConvertUnits(msk::LengthUnit::kMetre);
    x.truth = msk::CoordinatesFromTable(x.model, msk::ReadStorage(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot")));
    return x;
  }();
  return t;
}

// Solves every frame of `trc` (+ noise σ, m) and returns nq x frames.
Eigen::MatrixXd SolveAll(const msk::Model& model, const msk::MarkerTable& trc, double sigma, double* worst_rms, int* failed) {
  std::vector<msk::IkMarkerTask> tasks;
  for (int m = 0; m < static_cast<int>(model.markers.size()); ++m)
    if (trc.FindMarker(model.markers[m].name) >= 0) tasks.push_back({m, 1.0});
  msk::MarkerIk ik(model, tasks);
  std::mt19937 rng(17);
  std::normal_distribution<double> g(0.0, sigma > 0 ? sigma : 1.0);
  Eigen::VectorXd q = model.DefaultCoordinates();
  Eigen::Matrix3Xd targets(3, model.markers.size());
  Eigen::MatrixXd Q(model.num_coordinates(), trc.num_frames());
  *worst_rms = 0;
  *failed = 0;
  for (int f = 0; f < trc.num_frames(); ++f) {
    for (int m = 0; m < static_cast<int>(model.markers.size()); ++m) {
      targets.col(m) = trc.position(f, trc.FindMarker(model.markers[m].name));
      if (sigma > 0) targets.col(m) += Eigen::Vector3d(g(rng), g(rng), g(rng));
    }
    const msk::IkFrameResult r = ik.Solve(targets, q);
    *failed += r.status != msk::Status::kOk;
    *worst_rms = test::Worst(*worst_rms, r.rms_error);
    Q.col(f) = q;
  }
  return Q;
}

}  // namespace

TEST_CASE("ik: MoBL-ARMS noise-free synthetic markers give the motion back within 0.01 deg and 0.01 mm") {
  const Trial& t = Mobl();
  double rms;
  int failed;
  const Eigen::MatrixXd Q = SolveAll(t.model, t.trc, 0, &rms, &failed);
  CHECK(failed == 0);
  INFO("worst marker RMS " << rms * 1e3 << " mm");
  CHECK(rms < 1e-5);
  for (const char* name : kArm) {
    const int c = t.model.GetCoordinate(name);
    const double worst = (Q.row(c) - t.truth.row(c)).cwiseAbs().maxCoeff() * 180 / M_PI;
    INFO(name << ": worst " << worst << " deg");
    CHECK(worst < 0.01);
  }
}

TEST_CASE("ik: with 1 mm marker noise the arm coordinates stay within 1 deg RMS of the truth") {
  // 1 mm RMS marker error in 3-D (σ = 1/√3 mm per axis). With σ = 1 mm per axis the
  // least-squares optimum itself moves pro_sup by 1.5° RMS (its axis runs close to the forearm
  // markers), with the thorax free or locked: that is the estimator, not the solver.
  const Trial& t = Mobl();
  double rms;
  int failed;
  const Eigen::MatrixXd Q = SolveAll(t.model, t.trc, 1e-3 / std::sqrt(3.0), &rms, &failed);
  CHECK(failed == 0);
  for (const char* name : kArm) {
    const int c = t.model.GetCoordinate(name);
    const double e = std::sqrt((Q.row(c) - t.truth.row(c)).squaredNorm() / Q.cols()) * 180 / M_PI;
    INFO(name << ": RMS " << e << " deg");
    CHECK(e < 1.0);
  }
}

TEST_CASE("ik: missing markers are skipped for the frame, and a frame without markers is reported") {
  const Trial& t = Mobl();
  std::vector<msk::IkMarkerTask> tasks;
  for (int m = 0; m < static_cast<int>(t.model.markers.size()); ++m) tasks.push_back({m, 1.0});
  msk::MarkerIk ik(t.model, tasks);
  Eigen::Matrix3Xd targets(3, t.model.markers.size());
  for (int m = 0; m < static_cast<int>(t.model.markers.size()); ++m) targets.col(m) = t.trc.position(50, t.trc.FindMarker(t.model.markers[m].name));
  targets.col(t.model.GetMarker("R.Bicep")).setConstant(NAN);
  Eigen::VectorXd q = t.truth.col(49);
  const msk::IkFrameResult r = ik.Solve(targets, q);
  CHECK(r.status == msk::Status::kOk);
  CHECK(r.markers_used == static_cast<int>(t.model.markers.size()) - 1);
  CHECK((q - t.truth.col(50)).cwiseAbs().maxCoeff() < 1e-6);
  targets.setConstant(NAN);
  CHECK(ik.Solve(targets, q).status == msk::Status::kInvalidInput);
}

TEST_CASE("ik: one IkProblem shared by two threads, each with its own workspace, solves exactly as one MarkerIk alone") {
  const Trial& t = Mobl();
  std::vector<msk::IkMarkerTask> tasks;
  for (int m = 0; m < static_cast<int>(t.model.markers.size()); ++m)
    if (t.trc.FindMarker(t.model.markers[m].name) >= 0) tasks.push_back({m, 1.0});
  const int frames = std::min(40, t.trc.num_frames());
  std::vector<Eigen::Matrix3Xd> targets(static_cast<size_t>(frames), Eigen::Matrix3Xd(3, t.model.markers.size()));
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < static_cast<int>(t.model.markers.size()); ++m) targets[static_cast<size_t>(f)].col(m) = t.trc.position(f, t.trc.FindMarker(t.model.markers[m].name));
  auto solve = [&](const std::function<msk::IkFrameResult(const Eigen::Matrix3Xd&, Eigen::VectorXd&)>& frame) {
    Eigen::MatrixXd Q(t.model.num_coordinates(), frames);
    Eigen::VectorXd q = t.model.DefaultCoordinates();
    for (int f = 0; f < frames; ++f) {
      REQUIRE(frame(targets[static_cast<size_t>(f)], q).status == msk::Status::kOk);
      Q.col(f) = q;
    }
    return Q;
  };
  msk::MarkerIk alone(t.model, tasks);
  const Eigen::MatrixXd expected = solve([&](const Eigen::Matrix3Xd& x, Eigen::VectorXd& q) { return alone.Solve(x, q); });

  const msk::IkProblem problem(t.model, tasks);
  Eigen::MatrixXd by_thread[2];
  std::thread threads[2];
  for (int k = 0; k < 2; ++k)
    threads[k] = std::thread([&, k] {
      msk::IkWorkspace ws(problem);
      Eigen::MatrixXd Q(t.model.num_coordinates(), frames);
      Eigen::VectorXd q = t.model.DefaultCoordinates();
      for (int f = 0; f < frames; ++f) {
        (void)msk::SolveIk(problem, ws, targets[static_cast<size_t>(f)], q);
        Q.col(f) = q;
      }
      by_thread[k] = Q;
    });
  for (std::thread& th : threads) th.join();
  CHECK((by_thread[0].array() == expected.array()).all());  // bit for bit
  CHECK((by_thread[1].array() == expected.array()).all());

  // A workspace is sized for its problem; another problem's is refused, not overrun.
  const msk::IkProblem fewer(t.model, std::vector<msk::IkMarkerTask>(tasks.begin(), tasks.begin() + 3));
  msk::IkWorkspace wrong(fewer);
  Eigen::VectorXd q = t.model.DefaultCoordinates();
  CHECK_THROWS_AS(msk::SolveIk(problem, wrong, targets[0], q), std::invalid_argument);
}

TEST_CASE("ik: IkOptions::clamp false lets a clamped coordinate leave its range to follow the markers (the model is not copied)") {
  const Trial& t = Mobl();
  const int elbow = t.model.FindCoordinate("elbow_flexion");
  REQUIRE(elbow >= 0);
  const msk::Coordinate& co = t.model.coordinates[static_cast<size_t>(elbow)];
  REQUIRE(co.clamped);
  // Markers placed with the elbow 0.3 rad past its upper limit.
  Eigen::VectorXd truth = t.truth.col(0);
  truth[elbow] = co.range_max + 0.3;
  msk::ApplyCouplers(t.model, truth);
  msk::KinematicsWorkspace kin(t.model);
  msk::CalcBodyPoses(t.model, kin, truth);
  Eigen::Matrix3Xd targets(3, t.model.markers.size());
  msk::CalcMarkerPositions(t.model, kin, targets);
  std::vector<msk::IkMarkerTask> tasks;
  for (int m = 0; m < static_cast<int>(t.model.markers.size()); ++m) tasks.push_back({m, 1.0});
  msk::IkOptions loose;
  loose.clamp = false;
  Eigen::VectorXd q_clamped = t.truth.col(0), q_loose = t.truth.col(0);
  msk::MarkerIk clamped(t.model, tasks), free_of_range(t.model, tasks, {}, loose);
  REQUIRE(clamped.Solve(targets, q_clamped).status == msk::Status::kOk);
  const msk::IkFrameResult r = free_of_range.Solve(targets, q_loose);
  REQUIRE(r.status == msk::Status::kOk);
  CHECK(q_clamped[elbow] <= co.range_max);
  CHECK(q_loose[elbow] == Approx(truth[elbow]).margin(1e-6));
  CHECK(r.max_error < 1e-6);
}
