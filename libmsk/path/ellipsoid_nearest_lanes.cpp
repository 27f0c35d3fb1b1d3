// The fan's Newton iterations (path/internal/ellipsoid_nearest_lanes.hpp) on GCC/Clang vector
// lanes (path/internal/simd_lanes.hpp): each operation of GemsSextic::Step on four iterations
// at once, four such vectors in flight, and a lane whose iteration stops is refilled with the
// next one, so that no lane idles waiting for the slowest (lock-step groups of eight were slower
// than the scalar code: most of their lanes waited; one refilled vector was only 13 % faster:
// each step waits on its division).

#include "path/internal/ellipsoid_nearest_lanes.hpp"

#include "path/internal/simd_lanes.hpp"

namespace msk::internal {
namespace {

#if defined(MSK_SIMD_LANES)
constexpr int kStreams = 4;  // 16 iterations in flight (the fastest of 2–16 × 1–8 measured)

// Inlined into both compiled versions below, each with its own instruction set. kStreams
// independent vectors of lanes, so that one stream's division overlaps another's arithmetic; a
// lane whose iteration ends (or has run 64 steps) takes the next state.
__attribute__((always_inline)) inline void SolveLanes(GemsSextic* states, int n) {
  if (n <= 0) return;
  const Lanes zero = {};
  const Lanes a0 = zero + states[0].a2[0], a1 = zero + states[0].a2[1], a2 = zero + states[0].a2[2];
  const Lanes tol = zero + 1e-09, two = zero + 2.0;
  constexpr int S = kStreams;
  Lanes A[S], B[S], C[S], t[S];
  Mask steps[S], valid[S];
  int which[S][kLanes];
  int next = 0, live = 0;
  const Mask none = {}, one_step = none + 1, limit = none + 64;
  auto load = [&](int s, int l) {  // the next state into lane l of stream s, or the lane retired
    which[s][l] = next < n ? next++ : -1;
    steps[s][l] = 0;
    if (which[s][l] < 0) {
      valid[s][l] = 0;
      return;
    }
    const GemsSextic& g = states[which[s][l]];
    A[s][l] = g.A, B[s][l] = g.B, C[s][l] = g.C, t[s][l] = g.t;
    valid[s][l] = -1;
    ++live;
  };
  for (int s = 0; s < S; ++s) {
    A[s] = B[s] = C[s] = t[s] = zero;
    for (int l = 0; l < kLanes; ++l) load(s, l);
  }
  while (live > 0) {
    Lanes p[S], q[S], r[S];
    Mask done[S];
    long long any = 0;
    for (int s = 0; s < S; ++s) {
      p[s] = t[s] + a0, q[s] = t[s] + a1, r[s] = t[s] + a2;
      const Lanes pq = p[s] * q[s], pr = p[s] * r[s], qr = q[s] * r[s], pqr = pq * r[s];
      const Lanes f = pqr * pqr - A[s] * (qr * qr) - B[s] * (pr * pr) - C[s] * (pq * pq);
      const Lanes df = pqr * (qr + pr + pq) - A[s] * qr * (q[s] + r[s]) - B[s] * pr * (p[s] + r[s]) - C[s] * pq * (p[s] + q[s]);
      const Lanes stepped = t[s] - f / (two * df);
      steps[s] += one_step;
      // Stopped at |f| < 1e-9 (a NaN runs on, as std::abs's test does; t then stays) or after
      // 64 steps (t stepped once more, as Solve leaves it).
      const Mask converged = (Mask)(f < tol) & (Mask)(f > -tol);
      t[s] = (Lanes)(((Mask)t[s] & converged) | ((Mask)stepped & ~converged));
      done[s] = (converged | (Mask)(steps[s] >= limit)) & valid[s];
      for (int l = 0; l < kLanes; ++l) any |= done[s][l];
    }
    if (!any) continue;
    for (int s = 0; s < S; ++s)
      for (int l = 0; l < kLanes; ++l) {
        if (!done[s][l]) continue;
        GemsSextic& g = states[which[s][l]];  // this step was its last
        g.t = t[s][l], g.P = p[s][l], g.Q = q[s][l], g.R = r[s][l];
        --live;
        load(s, l);
      }
  }
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void SolveAvx2(GemsSextic* states, int n) { SolveLanes(states, n); }
#endif
void SolveBaseline(GemsSextic* states, int n) { SolveLanes(states, n); }
#endif

}  // namespace

void SolveGemsSextics(GemsSextic* states, int n, LaneInstructions instructions) {
#if defined(MSK_SIMD_LANES)
#if defined(__x86_64__)
  if (UseAvx2(instructions)) return SolveAvx2(states, n);
#endif
  SolveBaseline(states, n);
#else
  (void)instructions;
  for (int k = 0; k < n; ++k) states[k].Solve();  // no vector extensions: one by one
#endif
}

}  // namespace msk::internal
