#include "msk/id/coordinate_smoothing.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

TEST_CASE("quintic spline: reproduces quadratics exactly and differentiates a sine to O(h^4) inside") {
  const int n = 101;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0, 1);
  Eigen::MatrixXd y(n, 2);
  y.col(0) = (3 - 2 * t.array() + 5 * t.array().square()).matrix();  // 3rd and 4th derivatives zero: natural
  y.col(1) = (2 * M_PI * 1.5 * t.array()).sin().matrix();
  Eigen::MatrixXd dy, d2y;
  msk::QuinticSplineDerivatives(t, y, dy, d2y);
  CHECK((dy.col(0) - (-2 + 10 * t.array()).matrix()).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((d2y.col(0).array() - 10).abs().maxCoeff() < 1e-7);
  const double w = 2 * M_PI * 1.5;
  double e1 = 0, e2 = 0;
  for (int k = 10; k < n - 10; ++k) {
    e1 = test::Worst(e1, std::abs(dy(k, 1) - w * std::cos(w * t[k])));
    e2 = test::Worst(e2, std::abs(d2y(k, 1) + w * w * std::sin(w * t[k])));
  }
  INFO("interior errors: first derivative " << e1 << ", second " << e2);
  CHECK(e1 < 1e-6 * w);      // relative to the derivative's amplitude: 2e-7
  CHECK(e2 < 1e-5 * w * w);  // 4e-6
  CHECK_THROWS_WITH(msk::QuinticSplineDerivatives(t.head(2), y.topRows(2), dy, d2y), Catch::Contains("at least 3"));
}

TEST_CASE("OpenSim IIR low-pass: half-power at the cutoff per pass, unit DC gain, odd padding") {
  const double dt = 0.01, fc = 6;
  // Steady-state amplitude of a sine at the cutoff after forward and backward passes:
  // |H|² = 1/(1 + (tan(πfT)/tan(πf_cT))^6) = 1/2.
  const int n = 2000;
  Eigen::VectorXd x(n);
  for (int k = 0; k < n; ++k) x[k] = 1.5 + std::sin(2 * M_PI * fc * k * dt);
  const Eigen::VectorXd y = msk::OpenSimLowpassIir(x, dt, fc);
  double amp = 0;
  for (int k = 800; k < 1200; ++k) amp = test::Worst(amp, std::abs(y[k] - 1.5));
  CHECK(amp == Approx(0.5).epsilon(2e-3));
  const Eigen::VectorXd p = msk::OddPad((Eigen::VectorXd(4) << 1, 2, 4, 8).finished(), 2);
  CHECK(p.size() == 8);
  CHECK(p[0] == 2 * 1 - 4);
  CHECK(p[1] == 2 * 1 - 2);
  CHECK(p[6] == 2 * 8 - 4);
  CHECK(p[7] == 2 * 8 - 2);
}

TEST_CASE("coupled smoothing: dependent coordinates follow their couplers in q, u and u-dot, the independent ones are smoothed as if alone") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const std::vector<int> ind = m.IndependentCoordinates();
  const int n = 200, se = m.GetCoordinate("shoulder_elv"), ea = m.GetCoordinate("elv_angle");
  const double dt = 0.008;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd q(n, m.num_coordinates());
  for (int k = 0; k < n; ++k) {
    t[k] = k * dt;
    Eigen::VectorXd qk = m.DefaultCoordinates();
    qk[se] = 0.6 + 0.4 * std::sin(2 * M_PI * 0.7 * t[k]) + 0.004 * std::sin(2 * M_PI * 20 * t[k]);  // a motion and a 20 Hz ripple
    qk[ea] = 1.0 + 0.2 * t[k];
    msk::ApplyCouplers(m, qk);
    q.row(k) = qk.transpose();
  }
  std::vector<double> cutoffs(ind.size(), 4.0);
  const msk::SmoothedCoordinates s = msk::SmoothCoupledCoordinates(m, t, q, cutoffs);
  // The independent coordinates are smoothed exactly as one column alone.
  const msk::SmoothedCoordinates alone = msk::SmoothCoordinates(t, q.col(se), 4.0);
  CHECK((s.q.col(se) - alone.q.col(0)).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((s.udot.col(se) - alone.udot.col(0)).cwiseAbs().maxCoeff() < 1e-12);
  // The ripple is gone from shoulder_elv's acceleration: (2π·20)²·0.004 = 63 rad/s² before.
  // Checked away from the ends, where the odd-reflection padding bends the acceleration
  // toward zero.
  double worst = 0;
  for (int k = 50; k < n - 50; ++k) worst = test::Worst(worst, std::abs(s.udot(k, se) + std::pow(2 * M_PI * 0.7, 2) * 0.4 * std::sin(2 * M_PI * 0.7 * t[k])));
  INFO("shoulder_elv acceleration error after the 4 Hz filter: " << worst << " rad/s^2");
  CHECK(worst < 0.05);
  // Every dependent coordinate: q from its coupler; u and u-dot the time derivatives of that q
  // (central differences of the smoothed, coupled q).
  Eigen::MatrixXd du, d2u;
  msk::QuinticSplineDerivatives(t, s.q, du, d2u);
  for (int c = 0; c < m.num_coordinates(); ++c) {
    if (m.coordinates[static_cast<size_t>(c)].coupler < 0) continue;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd qk = s.q.row(k).transpose();
      msk::ApplyCouplers(m, qk);
      REQUIRE(std::abs(qk[c] - s.q(k, c)) < 1e-15);
    }
    for (int k = 10; k < n - 10; ++k) {
      REQUIRE(std::abs(du(k, c) - s.u(k, c)) < 1e-5);
      REQUIRE(std::abs(d2u(k, c) - s.udot(k, c)) < 1e-3);
    }
  }
  cutoffs.pop_back();
  CHECK_THROWS_WITH(msk::SmoothCoupledCoordinates(m, t, q, cutoffs), Catch::Contains("cutoffs"));
}

TEST_CASE("coordinate smoothing: times printed to the millisecond are resampled at the smallest step, as OpenSim's ID tool does") {
  // 60 Hz for 2.5 s printed with 3 decimals (steps of 0.016 and 0.017 s), as gait TRC files are.
  const int n = 151;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd q(n, 1);
  for (int k = 0; k < n; ++k) {
    t[k] = std::round(1000.0 * k / 60.0) / 1000.0;
    q(k, 0) = std::sin(2 * M_PI * 0.8 * t[k]);  // well below the 6 Hz cutoff
  }
  const msk::SmoothedCoordinates s = msk::SmoothCoordinates(t, q, 6.0);
  // Padded by 75 samples at each end: from −1.25 s in steps of 0.016 s; the frames kept run
  // from the last at or before 0 (−0.002 s) to the last at or before 2.5 s (2.494 s): 157.
  REQUIRE(s.t.size() == 157);
  CHECK(s.t[0] == Approx(-0.002).margin(1e-12));
  CHECK(s.t[156] == Approx(2.494).margin(1e-12));
  CHECK((s.t.tail(156) - s.t.head(156)).cwiseAbs().maxCoeff() == Approx(0.016).margin(1e-12));
  // The 0.8 Hz sine passes the filter nearly unchanged (IIR, two passes: gain > 0.999 there).
  double worst = 0;
  for (int k = 0; k < 157; ++k) worst = test::Worst(worst, std::abs(s.q(k, 0) - std::sin(2 * M_PI * 0.8 * s.t[k])));
  INFO("worst " << worst);
  CHECK(worst < 2e-3);
  // Uniform times keep their own frames.
  Eigen::VectorXd tu(n);
  for (int k = 0; k < n; ++k) tu[k] = k / 60.0;
  CHECK(msk::SmoothCoordinates(tu, q, 6.0).t.size() == n);
}
