// Marker IK against OpenSim 4.6 and by round trip on MoBL-ARMS (noise-free and noisy markers).

#include "msk/ik/marker_ik.hpp"

#include <catch2/catch.hpp>
#include <random>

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
