// Analytic moment arms (path/moment_arm.hpp) against central differences of the path length on
// four models at random poses: equal where the length is an explicit function of the contacts
// (no wrap active), and wrapped paths differenced exactly as before, under both conventions.

#include <catch2/catch.hpp>
#include <random>

#include "msk/io/osim_file.hpp"
#include "msk/path/moment_arm.hpp"
#include "support/paths.hpp"
#include "support/random_pose.hpp"

namespace {

struct Agreement {
  int analytic_paths = 0, differenced_paths = 0;
  double worst = 0;  // m, analytic − central differences, over pairs away from a switch
  int switching = 0;  // pairs whose h = 1e-6 and h = 1e-5 differences disagree (a switch inside the step)
};

Agreement Compare(const msk::Model& model, msk::PathConvention convention, int poses, unsigned seed) {
  std::vector<const msk::PathDescription*> paths;
  for (const msk::Muscle& mu : model.muscles) paths.push_back(&mu.path);
  const std::vector<int> coords = model.IndependentCoordinates();
  const Eigen::Index np = static_cast<Eigen::Index>(paths.size()), nc = static_cast<Eigen::Index>(coords.size());
  msk::PathWorkspace analytic(model, convention), differenced(model, convention), coarse(model, convention);
  Eigen::VectorXd L(np), Ld(np), Lc(np);
  Eigen::MatrixXd R(np, nc), Rd(np, nc), Rc(np, nc);
  std::mt19937 rng(seed);
  Agreement a;
  for (int p = 0; p < poses; ++p) {
    const Eigen::VectorXd q = test::RandomPose(model, rng);
    msk::CalcLengthsAndMomentArms(model, paths, q, coords, analytic, L, R);
    msk::CalcLengthsAndMomentArmsByDifferences(model, paths, q, coords, differenced, Ld, Rd, 1e-6);
    msk::CalcLengthsAndMomentArmsByDifferences(model, paths, q, coords, coarse, Lc, Rc, 1e-5);
    REQUIRE((L - Ld).cwiseAbs().maxCoeff() == 0.0);  // the same lengths
    for (Eigen::Index k = 0; k < np; ++k) {
      const bool by_differences = analytic.by_differences[static_cast<size_t>(k)];
      (by_differences ? a.differenced_paths : a.analytic_paths) += 1;
      for (Eigen::Index c = 0; c < nc; ++c) {
        if (by_differences) {
          CHECK(R(k, c) == Rd(k, c));  // differenced as before, to the bit
          continue;
        }
        // A conditional point or wrap switching inside ±1e-5 makes the differences step-dependent;
        // the analytic value is then the pose's own side, not comparable to a two-sided one.
        if (std::abs(Rd(k, c) - Rc(k, c)) > 1e-8) {
          ++a.switching;
          continue;
        }
        a.worst = std::max(a.worst, std::abs(R(k, c) - Rd(k, c)));
      }
    }
  }
  return a;
}

}  // namespace

TEST_CASE("paths: analytic moment arms equal -dL/dq by central differences where the length is explicit, on four models") {
  for (const char* file : test::kPathModels) {
    const msk::Model model = msk::ReadOsim(test::ProjectPath(file));
    for (const msk::PathConvention convention : {msk::PathConvention::kOpenSim, msk::PathConvention::kShortest}) {
      const Agreement a = Compare(model, convention, 20, 5);
      INFO(file << (convention == msk::PathConvention::kShortest ? " (shortest paths)" : " (OpenSim's rules)") << ": " << a.analytic_paths
                << " paths analytic, " << a.differenced_paths << " differenced, worst difference " << a.worst << " m, " << a.switching
                << " pairs switching inside the step");
      WARN(file << (convention == msk::PathConvention::kShortest ? " shortest" : " opensim") << ": analytic " << a.analytic_paths << ", differenced "
                << a.differenced_paths << ", worst " << a.worst << " m, switching " << a.switching);
      CHECK(a.analytic_paths > 0);
      // Central differences at h = 1e-6 carry ~1e-10 m of rounding (ε L / h) and h² L''' of truncation.
      CHECK(a.worst < 1e-8);
    }
  }
}
