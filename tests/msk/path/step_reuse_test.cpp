// A moment arm's steps reuse the pose's wrap solutions where a segment moved rigidly with its
// surface (path/geometry_path.cpp, kUnmoved) and take OpenSim's ellipsoid fan to first order
// about the pose's (path/ellipsoid_fan.cpp). Checked against central differences taken the plain
// way — every length at q ± h a fresh evaluation at that pose, nothing reused — on four models at
// random poses under OpenSim's rules.

#include <catch2/catch.hpp>
#include <random>

#include "msk/io/osim_file.hpp"
#include "msk/path/moment_arm.hpp"
#include "support/paths.hpp"
#include "support/random_pose.hpp"

TEST_CASE("paths: moment-arm steps that take wraps and fans from the pose equal plain central differences, on four models") {
  const double h = 1e-6;
  for (const char* file : test::kPathModels) {
    const msk::Model model = msk::ReadOsim(test::ProjectPath(file));
    std::vector<const msk::PathDescription*> paths;
    for (const msk::Muscle& mu : model.muscles) paths.push_back(&mu.path);
    const std::vector<int> coords = model.IndependentCoordinates();
    const Eigen::Index np = static_cast<Eigen::Index>(paths.size()), nc = static_cast<Eigen::Index>(coords.size());
    msk::PathWorkspace ws(model, msk::PathConvention::kOpenSim), plain(model, msk::PathConvention::kOpenSim);
    Eigen::VectorXd L(np), Lp(np), Lm(np), L0(np);
    Eigen::MatrixXd R(np, nc);
    std::mt19937 rng(11);
    double worst = 0;
    int compared = 0, wrapped = 0;
    for (int pose = 0; pose < 12; ++pose) {
      const Eigen::VectorXd q = test::RandomPose(model, rng);
      msk::CalcLengthsAndMomentArms(model, paths, q, coords, ws, L, R);
      msk::CalcPathLengths(model, paths, q, plain, L0);
      REQUIRE((L - L0).cwiseAbs().maxCoeff() == 0.0);  // the pose's lengths are untouched
      for (Eigen::Index c = 0; c < nc; ++c) {
        Eigen::VectorXd qs = q;
        qs[coords[static_cast<size_t>(c)]] += h;
        msk::CalcPathLengths(model, paths, qs, plain, Lp);
        qs[coords[static_cast<size_t>(c)]] -= 2 * h;
        msk::CalcPathLengths(model, paths, qs, plain, Lm);
        for (Eigen::Index k = 0; k < np; ++k) {
          if (!ws.by_differences[static_cast<size_t>(k)]) continue;
          // Where the two one-sided slopes agree (no switch or jump inside the step, so the
          // moment arm is the central difference): the reused and the plain one agree too.
          const double dp = (Lp[k] - L[k]) / h, dm = (L[k] - Lm[k]) / h;
          if (!(std::abs(dp - dm) < 1e-3)) continue;
          ++compared;
          worst = std::max(worst, std::abs(R(k, c) + (Lp[k] - Lm[k]) / (2 * h)));
        }
      }
      for (Eigen::Index k = 0; k < np; ++k) wrapped += ws.by_differences[static_cast<size_t>(k)];
    }
    WARN(file << ": " << wrapped << " wrapped path-poses, " << compared << " moment arms compared, worst reused - plain " << worst << " m");
    if (wrapped == 0) continue;  // gait10dof18musc: points only, no wraps
    CHECK(compared > 0);
    // Plain differences carry ~1e-10 m of rounding, and up to ~1e-6 m where an iteration of
    // OpenSim's stops one step sooner or later; a reused segment that had moved would be off by
    // its share of the moment arm (millimetres).
    CHECK(worst < 1e-5);
  }
}
