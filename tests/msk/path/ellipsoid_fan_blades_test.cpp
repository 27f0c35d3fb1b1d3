// The fan's blades on SIMD lanes (path/internal/ellipsoid_fan_blades.hpp) must be the scalar
// blade's to the last bit, unit vector and derivative alike: the fan sums 298 of them into the
// wrapping plane and its first-order form, OpenSim's lengths are matched to 1e-12 m through
// them, and a moment arm is a difference of such lengths over 2e-6 rad. Checked on both compiled
// versions (AVX2 where the processor has it, and the SSE2 baseline), with and without the
// derivative, over chords like the fan's, points inside and far outside, counts that do not
// fill the last vector, and iterations that stop off the surface (no derivative there).

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "path/internal/ellipsoid_fan_blades.hpp"
#include "support/fan_chord_points.hpp"

namespace {

using msk::internal::FanBlade;
using msk::internal::GemsSextic;
using msk::internal::LaneInstructions;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

struct Counts {
  int mismatches = 0, with_rate = 0, without_rate = 0;
};

// Blades of the states solved at points y, on lanes against one by one; every bit compared.
Counts Compare(const Eigen::Vector3d& semi, const std::vector<Eigen::Vector3d>& y, bool rate, LaneInstructions isa) {
  const int n = static_cast<int>(y.size());
  std::vector<GemsSextic> states;
  for (const Eigen::Vector3d& p : y) states.emplace_back(semi, p);
  msk::internal::SolveGemsSextics(states.data(), n, isa);
  std::vector<FanBlade> lanes(y.size());
  msk::internal::CalcFanBlades(states.data(), y.data(), n, rate, lanes.data(), isa);
  Counts c;
  for (size_t k = 0; k < y.size(); ++k) {
    const FanBlade alone = msk::internal::FanBladeAlone(states[k], y[k], rate);
    bool same = lanes[k].has_rate == alone.has_rate;
    for (int i = 0; i < 3; ++i) same = same && SameBits(lanes[k].v[i], alone.v[i]);
    if (same && alone.has_rate)
      for (int i = 0; i < 9; ++i) same = same && SameBits(lanes[k].K.data()[i], alone.K.data()[i]);
    c.mismatches += !same;
    (alone.has_rate ? c.with_rate : c.without_rate) += 1;
  }
  return c;
}

}  // namespace

TEST_CASE("ellipsoid fan blades: every blade and derivative on lanes is the scalar one, bit for bit, on both instruction sets") {
  std::mt19937 rng(20261225);
  for (const LaneInstructions isa : {LaneInstructions::kBest, LaneInstructions::kBaseline}) {
    for (const Eigen::Vector3d& semi : msk_test::kFanTestSemiAxes) {
      const std::vector<Eigen::Vector3d> y = msk_test::FanLikeChordPoints(rng, semi, 30, 298);
      for (const bool rate : {true, false}) {
        INFO("semi-axes " << semi.transpose() << ", " << y.size() << " points, rate " << rate << ", "
                          << (isa == LaneInstructions::kBest ? "best" : "baseline"));
        const Counts c = Compare(semi, y, rate, isa);
        CHECK(c.mismatches == 0);
        // With the derivative asked for, blades have one (the check compared them); without, none.
        if (rate) CHECK(c.with_rate > static_cast<int>(y.size()) / 10);
        else CHECK(c.with_rate == 0);
      }
    }
  }
}

TEST_CASE("ellipsoid fan blades: partial last vectors, points inside, far away and off the surface") {
  std::mt19937 rng(11);
  const Eigen::Vector3d semi(1.4, 0.9, 0.7);
  for (const LaneInstructions isa : {LaneInstructions::kBest, LaneInstructions::kBaseline}) {
    // Counts from one point up, none a multiple of the four lanes but the last.
    for (int n : {1, 2, 3, 5, 6, 7, 9, 297, 300}) {
      std::vector<Eigen::Vector3d> y = msk_test::FanLikeChordPoints(rng, semi, 1, n + 8);
      y.resize(static_cast<size_t>(n));
      INFO(n << " points");
      CHECK(Compare(semi, y, true, isa).mismatches == 0);
    }
    std::vector<Eigen::Vector3d> odd;
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 101; ++k) odd.push_back(0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(semi));  // inside
    for (int k = 0; k < 101; ++k) odd.push_back(1e4 * Eigen::Vector3d(u(rng), u(rng), u(rng)));                     // far outside
    for (int k = 0; k < 5; ++k) odd.push_back(Eigen::Vector3d(std::nan(""), 0.3, 0.2));                             // never stops
    const Counts c = Compare(semi, odd, true, isa);
    CHECK(c.mismatches == 0);
    CHECK(c.without_rate >= 5);  // the NaN points have none (and their unit vectors were compared)
  }
}
