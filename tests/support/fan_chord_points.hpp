#pragma once
// Points along chords through an ellipsoid like those OpenSim's fan samples
// (path/ellipsoid_fan.cpp): the white-box tests of its SIMD lanes take them as inputs.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "path/internal/ellipsoid_nearest_point.hpp"

namespace msk_test {

// Semi-axes the lanes' tests take: normalised ones of three shapes, a sphere and a small one.
inline const Eigen::Vector3d kFanTestSemiAxes[] = {{1.4, 0.9, 0.7}, {1.5, 0.75, 0.75}, {1, 1, 1}, {2.2, 0.5, 0.3}, {0.35, 0.2, 0.2}};

// `per_chord` evenly spaced points on each of `chords` random chords through an ellipsoid of
// OpenSim's normalised size (semi-axes summing to 3), their ends up to 2.5 semi-axes out; points
// within 2e-13 of a coordinate plane (OpenSim's planar case, which the lanes leave out) dropped.
inline std::vector<Eigen::Vector3d> FanLikeChordPoints(std::mt19937& rng, const Eigen::Vector3d& semi, int chords, int per_chord) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> y;
  for (int c = 0; c < chords; ++c) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p1 = 2.5 * a.cwiseProduct(semi), p2 = -2.5 * b.cwiseProduct(semi);
    for (int i = 1; i <= per_chord; ++i) {
      const Eigen::Vector3d p = p1 + (static_cast<double>(i) / (per_chord + 2)) * (p2 - p1);
      if (!msk::internal::GemsOnCoordinatePlane(p)) y.push_back(p);
    }
  }
  return y;
}

}  // namespace msk_test
