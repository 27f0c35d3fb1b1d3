// The fan's Newton iterations (path/internal/ellipsoid_nearest_lanes.hpp) on GCC/Clang vector
// lanes: each operation of GemsSextic::Step on four iterations at once, four such vectors in
// flight, and a lane whose iteration stops is refilled with the next one, so that no lane idles
// waiting for the slowest (lock-step groups of eight were slower than the scalar code: most of
// their lanes waited; one refilled vector was only 13 % faster: each step waits on its division). The
// lanes are compiled twice, for AVX2 (one instruction per operation) and for the x86-64 baseline
// SSE2 (two), and the processor picks once. Neither has fused multiply-adds, so every product
// and sum is rounded as the scalar code rounds it.

#include "path/internal/ellipsoid_nearest_lanes.hpp"

#include <cmath>
#include <cstring>

#include "path/internal/ellipsoid_nearest_point.hpp"

namespace msk::internal {
namespace {

// The scalar path, GemsSextic's own: where the compiler has no vector extensions.
[[maybe_unused]] void SolveOneByOne(const Eigen::Vector3d& semi, int n, const double* const y[3], double* const x[3]) {
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d yk(y[0][k], y[1][k], y[2][k]);
    GemsSextic sextic(semi, yk);
    for (int it = 0; it < 64 && !sextic.Step(); ++it) {
    }
    const Eigen::Vector3d xk = sextic.Point(yk);
    for (int i = 0; i < 3; ++i) x[i][k] = xk[i];
  }
}

#if defined(__GNUC__) || defined(__clang__)
#define MSK_NEWTON_LANES 1
constexpr int kLanes = 4, kStreams = 4;  // 16 iterations in flight (the fastest of 2–16 × 1–8 measured)
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
typedef long long Mask __attribute__((vector_size(kLanes * sizeof(double))));

// Where `m` is set, a; elsewhere b.
#define MSK_SELECT(m, a, b) ((Lanes)(((Mask)(a) & (m)) | ((Mask)(b) & ~(m))))

// Inlined into both compiled versions below, each with its own instruction set. The starts (the
// GemsSextic constructor) and the points (GemsSextic::Point) four at a time, the iterations on
// refilled lanes. `work` holds 4·n doubles.
__attribute__((always_inline)) inline void SolveLanes(const Eigen::Vector3d& semi, int n, const double* const y[3], double* const x[3], double* work) {
  double *A_in = work, *B_in = work + n, *C_in = work + 2 * n, *t_in = work + 3 * n;
  const Lanes zero = {};
  const Lanes a2v[3] = {zero + semi[0] * semi[0], zero + semi[1] * semi[1], zero + semi[2] * semi[2]};
  const Lanes av[3] = {zero + semi[0], zero + semi[1], zero + semi[2]}, amax = zero + semi.maxCoeff(), one = zero + 1.0;
  Lanes yv[3];
  int k = 0;
  for (; k + kLanes <= n; k += kLanes) {
    for (int i = 0; i < 3; ++i) std::memcpy(&yv[i], y[i] + k, sizeof(Lanes));
    const Lanes A = a2v[0] * yv[0] * yv[0], B = a2v[1] * yv[1] * yv[1], C = a2v[2] * yv[2] * yv[2];
    const Lanes u0 = yv[0] / av[0], u1 = yv[1] / av[1], u2 = yv[2] / av[2];
    const Lanes inside = u0 * u0 + u1 * u1 + u2 * u2;
    Lanes root;  // √|y|², lane by lane (the vector square root is as exact, but not in every compiler's vector extensions)
    const Lanes r2 = yv[0] * yv[0] + yv[1] * yv[1] + yv[2] * yv[2];
    for (int l = 0; l < kLanes; ++l) root[l] = std::sqrt(r2[l]);
    const Lanes t = MSK_SELECT((Mask)(inside < one), zero, amax * root);
    std::memcpy(A_in + k, &A, sizeof A);
    std::memcpy(B_in + k, &B, sizeof B);
    std::memcpy(C_in + k, &C, sizeof C);
    std::memcpy(t_in + k, &t, sizeof t);
  }
  for (; k < n; ++k) {
    const internal::GemsSextic start(semi, Eigen::Vector3d(y[0][k], y[1][k], y[2][k]));
    A_in[k] = start.A, B_in[k] = start.B, C_in[k] = start.C, t_in[k] = start.t;
  }
  // The iterations; P, Q, R of each one's last step overwrite its start's A, B, C.
  double *P = A_in, *Q = B_in, *R = C_in;
  const Lanes a0 = a2v[0], a1 = a2v[1], a2z = a2v[2];
  const Lanes tol = zero + 1e-09, two = zero + 2.0;
  // kStreams independent vectors of lanes, so that one stream's division overlaps another's
  // arithmetic; a lane whose iteration ends (or has run 64 steps) takes the next point.
  constexpr int S = kStreams;
  Lanes A[S], B[S], C[S], t[S];
  Mask steps[S], valid[S];
  int which[S][kLanes];
  int next = 0, live = 0;
  const Mask none = {}, one_step = none + 1, limit = none + 64;
  for (int s = 0; s < S; ++s) {
    A[s] = B[s] = C[s] = t[s] = zero;
    steps[s] = none;
    valid[s] = none;
    for (int l = 0; l < kLanes; ++l) {
      which[s][l] = next < n ? next++ : -1;
      if (which[s][l] < 0) continue;
      A[s][l] = A_in[which[s][l]], B[s][l] = B_in[which[s][l]], C[s][l] = C_in[which[s][l]], t[s][l] = t_in[which[s][l]];
      valid[s][l] = -1;
      ++live;
    }
  }
  while (live > 0) {
    Lanes p[S], q[S], r[S];
    Mask done[S];
    long long any = 0;
    for (int s = 0; s < S; ++s) {
      p[s] = t[s] + a0, q[s] = t[s] + a1, r[s] = t[s] + a2z;
      const Lanes pq = p[s] * q[s], pr = p[s] * r[s], qr = q[s] * r[s], pqr = pq * r[s];
      const Lanes f = pqr * pqr - A[s] * (qr * qr) - B[s] * (pr * pr) - C[s] * (pq * pq);
      const Lanes df = pqr * (qr + pr + pq) - A[s] * qr * (q[s] + r[s]) - B[s] * pr * (p[s] + r[s]) - C[s] * pq * (p[s] + q[s]);
      t[s] = t[s] - f / (two * df);
      steps[s] += one_step;
      // Stopped at |f| < 1e-9 (a NaN runs on, as std::abs's test does) or after 64 steps.
      done[s] = (((Mask)(f < tol) & (Mask)(f > -tol)) | (Mask)(steps[s] >= limit)) & valid[s];
      for (int l = 0; l < kLanes; ++l) any |= done[s][l];
    }
    if (!any) continue;
    for (int s = 0; s < S; ++s)
      for (int l = 0; l < kLanes; ++l) {
        if (!done[s][l]) continue;
        // This step was the iteration's last: its t + a_i² are the result.
        const int j = which[s][l];
        P[j] = p[s][l], Q[j] = q[s][l], R[j] = r[s][l];
        steps[s][l] = 0;
        if (next < n) {
          which[s][l] = next++;
          A[s][l] = A_in[which[s][l]], B[s][l] = B_in[which[s][l]], C[s][l] = C_in[which[s][l]], t[s][l] = t_in[which[s][l]];
        } else {
          which[s][l] = -1;
          valid[s][l] = 0;
          --live;
        }
      }
  }
  // The points a_i² y_i / (t + a_i²).
  Lanes d[3];
  for (k = 0; k + kLanes <= n; k += kLanes) {
    for (int i = 0; i < 3; ++i) std::memcpy(&yv[i], y[i] + k, sizeof(Lanes));
    std::memcpy(&d[0], P + k, sizeof(Lanes));
    std::memcpy(&d[1], Q + k, sizeof(Lanes));
    std::memcpy(&d[2], R + k, sizeof(Lanes));
    for (int i = 0; i < 3; ++i) {
      const Lanes xi = a2v[i] * yv[i] / d[i];
      std::memcpy(x[i] + k, &xi, sizeof xi);
    }
  }
  for (; k < n; ++k) {
    x[0][k] = semi[0] * semi[0] * y[0][k] / P[k];
    x[1][k] = semi[1] * semi[1] * y[1][k] / Q[k];
    x[2][k] = semi[2] * semi[2] * y[2][k] / R[k];
  }
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void SolveAvx2(const Eigen::Vector3d& semi, int n, const double* const y[3], double* const x[3], double* work) {
  SolveLanes(semi, n, y, x, work);
}
#endif
void SolveBaseline(const Eigen::Vector3d& semi, int n, const double* const y[3], double* const x[3], double* work) {
  SolveLanes(semi, n, y, x, work);
}
#endif

}  // namespace

void GemsNearestOnEllipsoidLanes(const Eigen::Vector3d& semi, int n, const double* const y[3], double* const x[3], double* work,
                                 LaneInstructions instructions) {
#if defined(MSK_NEWTON_LANES)
#if defined(__x86_64__)
  // __builtin_cpu_init: the CPU model is read before use even where this runs from another
  // library's constructor (GCC documents the call as needed there).
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  if (avx2 && instructions == LaneInstructions::kBest) return SolveAvx2(semi, n, y, x, work);
#endif
  SolveBaseline(semi, n, y, x, work);
#else
  (void)work, (void)instructions;
  SolveOneByOne(semi, n, y, x);
#endif
}

}  // namespace msk::internal
