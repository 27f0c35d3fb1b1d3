// Inputs the fuzz harnesses found (tests/fixtures/fuzz/README.md). Under the sanitizer job
// (scripts/sanitize.sh) undefined behaviour aborts the test; everywhere the lengths must be
// finite: where OpenSim's ellipsoid method is undefined the shortest wrap stands in.
#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/osim_file.hpp"
#include "msk/path/moment_arm.hpp"
#include "path/internal/step_count.hpp"
#include "support/paths.hpp"

TEST_CASE("fuzz regression: an ellipsoid wrap whose OpenSim tangent points are NaN gives finite lengths, no undefined behaviour") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("tests/fixtures/fuzz/osim_ellipsoid_nan_chord.osim"));
  std::vector<const msk::PathDescription*> paths;
  for (const auto& mu : m.muscles) paths.push_back(&mu.path);
  REQUIRE(!paths.empty());
  msk::PathWorkspace ws(m);
  Eigen::VectorXd L(static_cast<Eigen::Index>(paths.size()));
  msk::CalcPathLengths(m, paths, m.DefaultCoordinates(), ws, L);
  for (Eigen::Index k = 0; k < L.size(); ++k) {
    INFO(m.muscles[static_cast<size_t>(k)].name);
    CHECK(std::isfinite(L[k]));
    CHECK(L[k] >= 0);  // the mutant also dropped points of a path: a single point has length 0
  }
}

TEST_CASE("fuzz regression: step counts of the wrap methods from NaN, negative, huge and ordinary ratios") {
  CHECK(msk::internal::StepCount(std::nan(""), 499) == 0);
  CHECK(msk::internal::StepCount(-3.0, 499) == 0);
  CHECK(msk::internal::StepCount(1e300, 499) == 499);
  CHECK(msk::internal::StepCount(499.0, 499) == 499);
  CHECK(msk::internal::StepCount(3.7, 499) == 3);
  CHECK(msk::internal::StepCount(498.999, 499) == 498);
}
