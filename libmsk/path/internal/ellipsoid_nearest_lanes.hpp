#pragma once
// Many of OpenSim's "nearest" points on one ellipsoid at once, on SIMD lanes: the fan of its
// ellipsoid wrap (path/opensim_ellipsoid_wrap.cpp) finds 298 of them per wrap, and they were a
// third of a MoBL-ARMS frame's lengths and moment arms.

#include "path/internal/ellipsoid_nearest_point.hpp"

namespace msk::internal {

/// `instructions` kBaseline keeps to SSE2 (for the test that both versions agree).
enum class LaneInstructions { kBest, kBaseline };

/// GemsSextic::Solve for n states of one ellipsoid (the same semi-axes), as constructed: each
/// is left as Solve leaves it, P, Q, R those of its last step, for GemsSextic::Point. Every
/// operation is GemsSextic::Step's, in its order and without fused multiply-adds, so that each
/// point is the scalar one bit for bit (tests/msk/path/ellipsoid_nearest_lanes_test.cpp). The
/// iterations run four per AVX2 instruction where the processor has it (two on SSE2), a lane
/// refilled with the next state as soon as its iteration stops.
void SolveGemsSextics(GemsSextic* states, int n, LaneInstructions instructions = LaneInstructions::kBest);

}  // namespace msk::internal
