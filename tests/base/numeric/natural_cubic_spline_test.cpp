#include "base/numeric/natural_cubic_spline.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include "support/worst.hpp"

// A natural cubic spline is the unique C² piecewise cubic that interpolates its knots and has
// zero second derivative at both ends; these tests check exactly those properties.

TEST_CASE("cubic spline: interpolates, is C2 at the knots, has natural ends") {
  const int n = 40;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd y(n, 2);
  for (int k = 0; k < n; ++k) {
    t[k] = 0.05 * k + 0.01 * std::sin(3.0 * k);  // uneven spacing
    y(k, 0) = std::sin(2 * t[k]) + 0.3 * std::cos(7 * t[k]);
    y(k, 1) = std::exp(-t[k]) * (k % 3);
  }
  const base::NaturalCubicSpline s(t, y);
  Eigen::RowVectorXd a(2), b(2);
  // One-sided limits at a knot by linear extrapolation from each side, f(t∓) ≈ 2 f(t ∓ ε) − f(t ∓ 2ε),
  // exact for the (linear) second derivative and O(ε²) for value and slope.
  const double eps = 1e-6;
  auto limit = [&](double tk, double side, int d) {
    Eigen::RowVectorXd f1(2), f2(2);
    s.Evaluate(tk + side * eps, d, f1);
    s.Evaluate(tk + side * 2 * eps, d, f2);
    return Eigen::RowVectorXd(2 * f1 - f2);
  };
  double worst[3] = {0, 0, 0};
  for (int k = 0; k < n; ++k) {
    s.Evaluate(t[k], 0, a);
    CHECK((a - y.row(k)).cwiseAbs().maxCoeff() < 1e-13);
    if (k == 0 || k == n - 1) continue;
    for (int d : {0, 1, 2}) {  // the left and right pieces meet with the same value and slopes
      a = limit(t[k], -1, d);
      b = limit(t[k], +1, d);
      worst[d] = test::Worst(worst[d], (a - b).cwiseAbs().maxCoeff() / (1 + a.cwiseAbs().maxCoeff()));
    }
  }
  INFO("relative jumps at the knots: value " << worst[0] << ", slope " << worst[1] << ", curvature " << worst[2]);
  CHECK(worst[0] < 1e-8);
  CHECK(worst[1] < 1e-7);
  CHECK(worst[2] < 1e-7);
  s.Evaluate(t[0], 2, a);
  CHECK(a.cwiseAbs().maxCoeff() < 1e-12);
  s.Evaluate(t[n - 1], 2, a);
  CHECK(a.cwiseAbs().maxCoeff() < 1e-12);
  // Derivatives are those of the same cubic (central differences inside a piece).
  const double tm = 0.5 * (t[10] + t[11]), h = 1e-6;
  Eigen::RowVectorXd p(2), m(2), d1(2), d2(2);
  s.Evaluate(tm + h, 0, p);
  s.Evaluate(tm - h, 0, m);
  s.Evaluate(tm, 1, d1);
  CHECK((d1 - (p - m) / (2 * h)).cwiseAbs().maxCoeff() < 1e-8);
  s.Evaluate(tm + h, 1, p);
  s.Evaluate(tm - h, 1, m);
  s.Evaluate(tm, 2, d2);
  CHECK((d2 - (p - m) / (2 * h)).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("cubic spline: reproduces a straight line exactly and resamples 125 Hz onto 100 Hz accurately") {
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(126, 0, 1);  // 125 Hz for 1 s
  const Eigen::MatrixXd line = (3.0 * t.array() - 1).matrix();
  const base::NaturalCubicSpline s(t, line);
  const Eigen::VectorXd t100 = Eigen::VectorXd::LinSpaced(101, 0, 1);
  CHECK((s.Sample(t100) - (3.0 * t100.array() - 1).matrix()).cwiseAbs().maxCoeff() < 1e-13);
  CHECK((s.Sample(t100, 1).array() - 3).abs().maxCoeff() < 1e-11);
  // A 2 Hz wrench component: interior error O(h⁴).
  const Eigen::MatrixXd wave = (2 * M_PI * 2 * t.array()).sin().matrix();
  const base::NaturalCubicSpline w(t, wave);
  const Eigen::VectorXd inner = t100.segment(10, 81);
  const double err = (w.Sample(inner) - (2 * M_PI * 2 * inner.array()).sin().matrix()).cwiseAbs().maxCoeff();
  INFO("interior resampling error " << err);
  CHECK(err < 1e-6);
}

TEST_CASE("cubic spline: bad samples and extrapolation are errors") {
  Eigen::VectorXd t(3);
  t << 0, 0.1, 0.1;
  CHECK_THROWS_WITH(base::NaturalCubicSpline(t, Eigen::MatrixXd::Zero(3, 1)), Catch::Contains("increase strictly"));
  CHECK_THROWS_WITH(base::NaturalCubicSpline(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 1)), Catch::Contains("at least 2"));
  t << 0, 0.1, 0.2;
  const base::NaturalCubicSpline s(t, Eigen::MatrixXd::Ones(3, 1));
  Eigen::RowVectorXd out(1);
  CHECK_THROWS_AS(s.Evaluate(0.3, 0, out), std::out_of_range);
}
