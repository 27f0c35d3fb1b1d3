#pragma once
// Points along chords through an ellipsoid like those OpenSim's fan samples
// (path/ellipsoid_fan.cpp): the white-box tests of its SIMD lanes take them as inputs.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "path/internal/ellipsoid_nearest_point.hpp"

namespace msk_test {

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
