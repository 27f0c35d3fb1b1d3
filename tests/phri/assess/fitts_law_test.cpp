#include "phri/assess/fitts_law.hpp"

#include <catch2/catch.hpp>

#include "msk/io/csv_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {
const double kA[10] = {0.75, 0.96, 1.41, 0.26, 0.92, 0.92, 1.09, 1.09, 0.79, 0.75};  // thesis Table 4.1
const double kB[10] = {0.17, 0.02, 0.19, 0.55, 0.15, 0.18, 0.07, 0.07, 0.09, 0.06};
}  // namespace

TEST_CASE("fitts: noise-free times from the thesis' Table 4.1 give a and b back to 1e-12") {
  std::vector<double> ids;
  for (double D : {120.0, 180.0, 240.0})
    for (double W : {18.75, 37.5, 56.25}) ids.push_back(phri::IndexOfDifficulty(D, W));
  CHECK(phri::IndexOfDifficulty(240, 18.75) == Approx(std::log2(25.6)));
  const Eigen::Map<const Eigen::VectorXd> x(ids.data(), static_cast<Eigen::Index>(ids.size()));
  for (int p = 0; p < 10; ++p) {
    const Eigen::VectorXd y = (kA[p] + kB[p] * x.array()).matrix();
    const phri::FittsFit f = phri::FitFittsLaw(x, y);
    CHECK(std::abs(f.a - kA[p]) < 1e-12);
    CHECK(std::abs(f.b - kB[p]) < 1e-12);
    CHECK(f.r2 == Approx(1.0).margin(1e-12));
  }
}

TEST_CASE("fitts: on noisy trials R², p-values and the per-I_d t-tests equal SciPy's within 1e-9") {
  const msk::CsvTable trials = msk::ReadCsv(test::ProjectPath("tests/fixtures/assess/fitts_trials.csv"), msk::CsvMissing::kAllowed);
  const msk::CsvTable fits = msk::ReadCsv(test::ProjectPath("tests/fixtures/assess/fitts_scipy_fit.csv"), msk::CsvMissing::kAllowed);
  const msk::CsvTable tests = msk::ReadCsv(test::ProjectPath("tests/fixtures/assess/fitts_scipy_ttest.csv"), msk::CsvMissing::kAllowed);
  auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); };
  double worst = 0;
  int conditions = 0;
  for (int p = 1; p <= 10; ++p) {
    std::vector<double> x, y;
    for (Eigen::Index r = 0; r < trials.values.rows(); ++r)
      if (trials.values(r, 0) == p) {
        x.push_back(phri::IndexOfDifficulty(trials.values(r, 1), trials.values(r, 2)));
        y.push_back(trials.values(r, 3));
      }
    const Eigen::Map<const Eigen::VectorXd> X(x.data(), static_cast<Eigen::Index>(x.size())), Y(y.data(), static_cast<Eigen::Index>(y.size()));
    const phri::FittsFit f = phri::FitFittsLaw(X, Y);
    const Eigen::RowVectorXd ref = fits.values.row(p - 1);
    worst = test::Worst({worst, rel(f.a, ref[1]), rel(f.b, ref[2]), rel(f.r2, ref[3]), rel(f.p_slope, ref[4]), rel(f.stderr_b, ref[5])});
    for (const auto& c : phri::TestFittsConditions(f, X, Y)) {
      for (Eigen::Index r = 0; r < tests.values.rows(); ++r)
        if (tests.values(r, 0) == p && std::abs(tests.values(r, 1) - c.index_of_difficulty) < 1e-12) {
          worst = test::Worst({worst, rel(c.test.t, tests.values(r, 2)), rel(c.test.p, tests.values(r, 3))});
          ++conditions;
        }
    }
  }
  INFO("worst relative difference " << worst);
  CHECK(conditions == tests.values.rows());  // 7 distinct indices of difficulty per participant (2D/W = 6.4 and 12.8 twice)
  CHECK(conditions == 70);
  CHECK(worst < 1e-9);
}
