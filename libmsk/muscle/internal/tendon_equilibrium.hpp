#pragma once
// The static equilibrium both muscle models solve (Millard 2012 and Thelen 2003): the fibre
// length x along the tendon where the tendon force equals the fibre force along it. The
// residual r(x) = tendon force − fibre force along the tendon falls as the fibre lengthens (on
// the curves' domain), so the root is bracketed between the shortest fibre and l_MT − l_Ts and
// found by Newton steps (central-difference slope) kept inside the bracket.

#include <algorithm>
#include <cmath>

#include "msk/muscle/millard_muscle.hpp"  // MuscleState

namespace msk::internal {

/// `state_at(x)` gives the MuscleState with its residual at fibre length x along the tendon.
/// `tol` is the residual tolerance (N), `l_mt` the MTU length (scales the bracket's stop).
template <class StateAt>
MuscleState SolveTendonEquilibrium(const StateAt& state_at, double lo, double hi, double tol, double l_mt) {
  MuscleState s_lo = state_at(lo);
  if (s_lo.residual <= 0) {  // the tendon is slack even with the shortest fibre
    s_lo.at_min_fiber_length = true;
    return s_lo;
  }
  MuscleState s = state_at(hi);
  if (s.residual > 0) return s;  // cannot happen: the tendon is slack at x = l_MT − l_Ts
  double x = 0.5 * (lo + hi);
  s = state_at(x);
  for (int it = 0; it < 200 && std::abs(s.residual) > tol; ++it) {
    if (s.residual > 0) lo = x;
    else hi = x;
    const double e = 1e-9 * std::max(x, 1e-6);
    const double slope = (state_at(x + e).residual - state_at(x - e).residual) / (2 * e);
    double next = slope != 0 ? x - s.residual / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo < 1e-16 * l_mt) break;
    x = next;
    s = state_at(x);
  }
  return s;
}

}  // namespace msk::internal
