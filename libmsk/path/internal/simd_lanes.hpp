#pragma once
// The vector lanes the ellipsoid fan's per-point work runs on (path/ellipsoid_nearest_lanes.cpp,
// path/ellipsoid_fan_blades.cpp): GCC/Clang vector types of four doubles, compiled once for AVX2
// (one instruction per operation) and once for the x86-64 baseline SSE2 (two), the processor
// choosing at run time. Neither version has fused multiply-adds, so every product and sum is
// rounded as the scalar code rounds it.

#include "path/internal/ellipsoid_nearest_lanes.hpp"

namespace msk::internal {

#if defined(__GNUC__) || defined(__clang__)
#define MSK_SIMD_LANES 1
constexpr int kLanes = 4;
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
typedef long long Mask __attribute__((vector_size(kLanes * sizeof(double))));

// True where the AVX2 version is to run: asked for the best and the processor has it.
inline bool UseAvx2(LaneInstructions instructions) {
#if defined(__x86_64__)
  // __builtin_cpu_init: the CPU model is read before use even where this runs from another
  // library's constructor (GCC documents the call as needed there).
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return avx2 && instructions == LaneInstructions::kBest;
#else
  (void)instructions;
  return false;
#endif
}
#endif

}  // namespace msk::internal
