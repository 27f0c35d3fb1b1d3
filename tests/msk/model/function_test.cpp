#include "msk/model/function.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "base/numeric/natural_cubic_spline.hpp"

using msk::Function;

TEST_CASE("function: constant, linear, polynomial and multiplier equal their formulas") {
  const Function c = Function::Constant(2.5);
  CHECK(c.Value(-3) == 2.5);
  CHECK(c.Derivative(1) == 0.0);
  const Function l = Function::Linear(-2.0, 0.5);
  CHECK(l.Value(1.5) == Approx(-2.5).margin(1e-15));
  CHECK(l.Derivative(7) == -2.0);
  CHECK_FALSE(l.IsIdentity());
  CHECK(Function::Linear(1, 0).IsIdentity());
  // y = 3x^3 - 2x + 4 (coefficients highest power first, as OpenSim)
  const Function p = Function::Polynomial({3, 0, -2, 4});
  for (double x : {-1.3, 0.0, 0.7, 2.0}) {
    CHECK(p.Value(x) == Approx(3 * x * x * x - 2 * x + 4).margin(1e-13));
    CHECK(p.Derivative(x) == Approx(9 * x * x - 2).epsilon(1e-14).margin(1e-14));
    CHECK(p.SecondDerivative(x) == Approx(18 * x).margin(1e-13));
  }
  const Function m = Function::Multiplier(p, -0.5);
  CHECK(m.Value(0.7) == Approx(-0.5 * p.Value(0.7)).epsilon(1e-15));
  CHECK(m.Derivative(0.7) == Approx(-0.5 * p.Derivative(0.7)).epsilon(1e-15));
}

TEST_CASE("function: piecewise linear interpolates and extends its end segments") {
  const Function f = Function::PiecewiseLinear({-1, 0, 2}, {1, 0, 4});
  CHECK(f.Value(-0.5) == Approx(0.5));
  CHECK(f.Value(1.0) == Approx(2.0));
  CHECK(f.Derivative(1.0) == Approx(2.0));
  CHECK(f.Value(-2.0) == Approx(2.0));  // first segment continued
  CHECK(f.Value(3.0) == Approx(6.0));   // last segment continued
}

TEST_CASE("function: the FMM (SimmSpline) spline reproduces cubics from 4 knots and quadratics from 3") {
  // [FMM 1977]: the end conditions match the third derivative of the cubic through the end
  // knots, so any cubic is reproduced exactly; with three knots the third derivative is zero.
  auto cubic = [](double x) { return x * x * x - 2 * x + 1; };
  auto dcubic = [](double x) { return 3 * x * x - 2; };
  std::vector<double> xs{0, 0.5, 1.3, 2, 3}, ys;
  for (double x : xs) ys.push_back(cubic(x));
  const Function s = Function::SimmSpline(xs, ys);
  for (double x : {0.1, 0.77, 1.9, 2.5, 2.999}) {
    CHECK(s.Value(x) == Approx(cubic(x)).margin(1e-12));
    CHECK(s.Derivative(x) == Approx(dcubic(x)).margin(1e-11));
    CHECK(s.SecondDerivative(x) == Approx(6 * x).margin(1e-10));
  }
  // Beyond the knots: the end tangent.
  CHECK(s.Value(4.0) == Approx(cubic(3) + dcubic(3) * 1.0).margin(1e-10));
  CHECK(s.Value(-1.0) == Approx(cubic(0) - dcubic(0) * 1.0).margin(1e-10));
  const Function q = Function::SimmSpline({-1, 0.5, 2}, {1, 0.25, 4});
  for (double x : {-0.5, 0.0, 1.2}) CHECK(q.Value(x) == Approx(x * x).margin(1e-12));
  const Function line = Function::SimmSpline({0, 2.61799}, {0, -0.633555});
  CHECK(line.Value(1.0) == Approx(-0.633555 / 2.61799).epsilon(1e-14));
}

TEST_CASE("function: natural cubic spline has zero end curvature (analytic 3-knot case)") {
  // Knots (0,0) (1,1) (2,0): M1 = -3, so on [0,1] y = 1.5x - 0.5x^3.
  const Function s = Function::NaturalCubicSpline({0, 1, 2}, {0, 1, 0});
  CHECK(s.Value(0.5) == Approx(0.6875).epsilon(1e-14));
  CHECK(s.Derivative(0.5) == Approx(1.5 - 1.5 * 0.25).epsilon(1e-14));
  CHECK(s.SecondDerivative(0.0) == Approx(0.0).margin(1e-14));
  CHECK(s.SecondDerivative(2.0) == Approx(0.0).margin(1e-14));
  CHECK(s.Value(1.5) == Approx(0.6875).epsilon(1e-14));  // symmetric
}

TEST_CASE("function: a model's NaturalCubicSpline is the toolkit's natural spline (libbase), value, slope and curvature") {
  // The same interpolant in two evaluation forms: the model's piece polynomials built from the
  // knot second derivatives libbase solves, and libbase's own A/B form. Uneven knots, 2 to 30.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(0.05, 1.0), value(-5.0, 5.0);
  double worst[3] = {0, 0, 0};
  for (int n = 2; n <= 30; ++n) {
    std::vector<double> x(static_cast<size_t>(n)), y(static_cast<size_t>(n));
    double t = -1;
    for (int i = 0; i < n; ++i) {
      t += step(rng);
      x[static_cast<size_t>(i)] = t;
      y[static_cast<size_t>(i)] = value(rng);
    }
    const Function f = Function::NaturalCubicSpline(x, y);
    const base::NaturalCubicSpline g(Eigen::Map<const Eigen::VectorXd>(x.data(), n), Eigen::Map<const Eigen::MatrixXd>(y.data(), n, 1));
    Eigen::RowVectorXd out(1);
    for (int k = 0; k <= 200; ++k) {
      const double q = x.front() + (x.back() - x.front()) * k / 200.0;
      g.Evaluate(q, 0, out);
      worst[0] = std::max(worst[0], std::abs(f.Value(q) - out[0]));
      g.Evaluate(q, 1, out);
      worst[1] = std::max(worst[1], std::abs(f.Derivative(q) - out[0]));
      g.Evaluate(q, 2, out);
      worst[2] = std::max(worst[2], std::abs(f.SecondDerivative(q) - out[0]));
    }
  }
  CHECK(worst[0] < 1e-12);
  CHECK(worst[1] < 1e-11);
  CHECK(worst[2] < 1e-10);
}

TEST_CASE("function: bad knots are rejected with the reason") {
  CHECK_THROWS_WITH(Function::SimmSpline({0, 0}, {1, 2}), Catch::Contains("increase strictly"));
  CHECK_THROWS_WITH(Function::PiecewiseLinear({0, 1, 2}, {1, 2}), Catch::Contains("3 x values but 2 y values"));
  CHECK_THROWS_WITH(Function::NaturalCubicSpline({0}, {1}), Catch::Contains("at least 2 knots"));
}
