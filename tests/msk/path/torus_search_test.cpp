// Where OpenSim's torus puts its tube: the point a MINPACK lmdif search stops at on WrapTorus's
// residual. The stop (xtol = 1e-4) depends on the search's path and that on the last bits of
// each operation, so the search's arithmetic is checked point by point against SciPy's MINPACK
// on 1001 segments (tests/fixtures/scipy/torus_search.csv, scripts/make_minpack_fixture.py),
// with MINPACK's own Jacobian step; OpenSim's variant (a constant step) is checked by OpenSim's
// own lengths and moment arms (moment_arm_test.cpp). A reproduction that
// took the same steps in a different order (a closed-form Levenberg parameter, the residual
// summed differently) stopped up to 6e-9 m away on 1.6 % of them, and put ECRL's, INFSP's and
// TMIN's moment arms off OpenSim's −dL/dq.

#include <catch2/catch.hpp>

#include "msk/io/csv_file.hpp"
#include "path/internal/opensim_torus_point.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

TEST_CASE("torus: the tube's placement is where MINPACK's lmdif stops, to the last bits, on 1001 segments") {
  const msk::CsvTable t = msk::ReadCsv(test::ProjectPath("tests/fixtures/scipy/torus_search.csv"), msk::CsvMissing::kAllowed);
  REQUIRE(t.values.rows() == 1001);
  int exact = 0;
  double worst = 0;
  for (Eigen::Index i = 0; i < t.values.rows(); ++i) {
    const auto row = t.values.row(i);
    const Eigen::Vector3d p1(row[0], row[1], row[2]), p2(row[3], row[4], row[5]), ref(row[7], row[8], row[9]);
    const Eigen::Vector3d x = msk::internal::MinpackTorusSearchPoint(p1, p2, row[6]);
    const double d = (x - ref).norm();
    worst = test::Worst(worst, d);
    if (d <= 1e-15) ++exact;
  }
  INFO("worst distance to MINPACK's stop: " << worst << " m");
  CHECK(exact == 1001);
  CHECK(worst <= 1e-15);
}
