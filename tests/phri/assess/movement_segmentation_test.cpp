#include "phri/assess/movement_segmentation.hpp"

#include <catch2/catch.hpp>

// A minimum-jerk reach of D = 0.18 m in T = 1.2 s between 0.5 s rests, sampled at 100 Hz:
// its speed D/T (30τ² − 60τ³ + 30τ⁴) crosses 2.5 cm/s where the quartic says.
TEST_CASE("segmentation: a minimum-jerk reach starts and ends where its speed crosses 2.5 cm/s") {
  const double D = 0.18, T = 1.2, rest = 0.5, dt = 0.01;
  const int n = static_cast<int>((T + 2 * rest) / dt) + 1;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd path = Eigen::MatrixXd::Zero(n, 2);
  for (int k = 0; k < n; ++k) {
    t[k] = k * dt;
    const double tau = std::clamp((t[k] - rest) / T, 0.0, 1.0);
    const double s = D * (10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5));
    path(k, 0) = 0.6 + 0.8 * s;  // a diagonal reach in the plane
    path(k, 1) = -0.1 + 0.6 * s;
  }
  const Eigen::VectorXd speed = phri::PathSpeed(t, path);
  // Analytic crossing: 30τ²(1 − τ)² = 0.025 T / D, the smaller root τ* and its mirror 1 − τ*.
  const double c = std::sqrt(0.025 * T / D / 30);  // τ(1 − τ) = c
  const double tau_star = 0.5 - std::sqrt(0.25 - c);
  const phri::MovementSegment seg = phri::SegmentMovement(speed, 0.025, 0.025);
  REQUIRE(seg.found);
  CHECK(t[seg.peak] == Approx(rest + T / 2).margin(dt));
  CHECK(t[seg.start] == Approx(rest + tau_star * T).margin(dt));
  CHECK(t[seg.end] == Approx(rest + (1 - tau_star) * T).margin(dt));
  CHECK(speed[seg.start] >= 0.025);
  CHECK(speed[seg.start - 1] < 0.025);
  CHECK(speed[seg.end] >= 0.025);
  CHECK(speed[seg.end + 1] < 0.025);
  // The peak speed of a minimum-jerk reach is 1.875 D/T.
  CHECK(speed.maxCoeff() == Approx(1.875 * D / T).epsilon(1e-3));
  // Never fast enough: nothing found.
  CHECK_FALSE(phri::SegmentMovement(speed, 1.0, 1.0).found);
}
