// The ellipsoid fan's nearest points on SIMD lanes (path/internal/ellipsoid_nearest_lanes.hpp)
// must be GemsNearestOnEllipsoid's to the last bit: the fan sums 298 of them into the wrapping
// plane, OpenSim's lengths are matched to 1e-12 m through it, and a moment arm is a difference of
// such lengths over 2e-6 rad. Checked on both compiled versions (AVX2 where the processor has it,
// and the SSE2 baseline) against the scalar iteration, over chords like the fan's, points inside
// and far outside, counts that do not fill the last lanes, and points whose iteration runs its 64
// steps (NaN in, NaN out, as the scalar code gives).

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "path/internal/ellipsoid_nearest_lanes.hpp"
#include "support/fan_chord_points.hpp"

namespace {

using msk::internal::LaneInstructions;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

struct Points {
  std::vector<double> coordinate[3];
  void Add(const Eigen::Vector3d& y) {
    for (int c = 0; c < 3; ++c) coordinate[c].push_back(y[c]);
  }
  int size() const { return static_cast<int>(coordinate[0].size()); }
  Eigen::Vector3d at(int k) const {
    const size_t u = static_cast<size_t>(k);
    return Eigen::Vector3d(coordinate[0][u], coordinate[1][u], coordinate[2][u]);
  }
};

// How many of the points' lane results (point or final t) differ in any bit from the scalar code's.
int Mismatches(const Eigen::Vector3d& semi, const Points& points, LaneInstructions instructions, int* long_runs = nullptr) {
  const int n = points.size();
  std::vector<msk::internal::GemsSextic> states;
  for (int k = 0; k < n; ++k) states.emplace_back(semi, points.at(k));
  msk::internal::SolveGemsSextics(states.data(), n, instructions);
  int bad = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d yk = points.at(k);
    REQUIRE_FALSE(msk::internal::GemsOnCoordinatePlane(yk));  // the lanes take the general case only
    const Eigen::Vector3d ref = msk::internal::GemsNearestOnEllipsoid(semi, yk), x = states[static_cast<size_t>(k)].Point(yk);
    // The state is left as GemsSextic::Solve leaves it (its t as well as its point).
    msk::internal::GemsSextic alone(semi, yk);
    int it = 0;
    while (it < 64 && !alone.Step()) ++it;
    if (long_runs) *long_runs += it == 64;
    bool same = SameBits(states[static_cast<size_t>(k)].t, alone.t);
    for (int c = 0; c < 3; ++c) same = same && SameBits(x[c], ref[c]);
    bad += !same;
  }
  return bad;
}

// Fan-like chord points (support/fan_chord_points.hpp), as Points.
Points Chords(std::mt19937& rng, const Eigen::Vector3d& semi, int chords, int per_chord) {
  Points p;
  for (const Eigen::Vector3d& y : msk_test::FanLikeChordPoints(rng, semi, chords, per_chord)) p.Add(y);
  return p;
}

}  // namespace

TEST_CASE("ellipsoid fan lanes: every nearest point is the scalar iteration's, bit for bit, on both instruction sets") {
  std::mt19937 rng(20261224);
  for (const LaneInstructions isa : {LaneInstructions::kBest, LaneInstructions::kBaseline}) {
    for (const Eigen::Vector3d& semi : msk_test::kFanTestSemiAxes) {
      const Points p = Chords(rng, semi, 40, 298);
      INFO("semi-axes " << semi.transpose() << ", " << p.size() << " points, " << (isa == LaneInstructions::kBest ? "best" : "baseline"));
      CHECK(p.size() > 11000);
      CHECK(Mismatches(semi, p, isa) == 0);
    }
  }
}

TEST_CASE("ellipsoid fan lanes: partial last lanes, points inside, far away and NaN (64 steps)") {
  std::mt19937 rng(7);
  const Eigen::Vector3d semi(1.4, 0.9, 0.7);
  for (const LaneInstructions isa : {LaneInstructions::kBest, LaneInstructions::kBaseline}) {
    // Counts from one point to more than the 16 lanes in flight, none a multiple of them.
    for (int n : {1, 2, 3, 5, 15, 17, 33, 299}) {
      Points p = Chords(rng, semi, 1, n + 4);
      while (p.size() > n) {
        for (auto& c : p.coordinate) c.pop_back();
      }
      INFO(n << " points");
      CHECK(Mismatches(semi, p, isa) == 0);
    }
    Points odd;
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 200; ++k) odd.Add(0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(semi));  // inside: t starts at 0
    for (int k = 0; k < 200; ++k) odd.Add(1e4 * Eigen::Vector3d(u(rng), u(rng), u(rng)));                    // far outside
    for (int k = 0; k < 5; ++k) odd.Add(Eigen::Vector3d(std::nan(""), 0.3, 0.2));                            // never stops
    int long_runs = 0;
    CHECK(Mismatches(semi, odd, isa, &long_runs) == 0);
    CHECK(long_runs >= 5);  // the NaN points ran their 64 steps (and were checked)
  }
}
