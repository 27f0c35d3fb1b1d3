#pragma once
// Many of OpenSim's "nearest" points on an ellipsoid at once, on SIMD lanes: the fan of its
// ellipsoid wrap (path/opensim_ellipsoid_wrap.cpp) finds 298 of them per wrap, and they were a
// third of a MoBL-ARMS frame's lengths and moment arms.

#include <Eigen/Core>

namespace msk::internal {

/// GemsNearestOnEllipsoid's general (off-plane) case for n points y (y[0..2]: their x, y and z
/// coordinates, none within 2e-13 of a coordinate plane), into x[0..2]; `work` holds 4·n
/// doubles. Every operation is GemsSextic's, in its order and without fused multiply-adds, so
/// that each point is the scalar one bit for bit (tests/msk/path/ellipsoid_nearest_lanes_test.cpp).
/// The Newton iterations run four per AVX2 instruction where the processor has it (two on
/// SSE2), a lane refilled with the next point as soon as its iteration stops.
/// `instructions` kBaseline keeps to SSE2 (for the test that both versions agree).
enum class LaneInstructions { kBest, kBaseline };
void GemsNearestOnEllipsoidLanes(const Eigen::Vector3d& semi, int n, const double* const y[3], double* const x[3], double* work,
                                 LaneInstructions instructions = LaneInstructions::kBest);

}  // namespace msk::internal
