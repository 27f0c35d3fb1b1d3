#pragma once
// A number of steps from a length ratio, as the wrap methods subdivide their surface paths. The
// ratio can be NaN (OpenSim's undefined wraps) or huge (a corrupt model), and converting those
// to int is undefined behaviour: NaN and negatives give 0, anything from `cap` on gives `cap`.

namespace msk::internal {

inline int StepCount(double ratio, int cap) {
  if (!(ratio > 0)) return 0;
  return ratio < cap ? static_cast<int>(ratio) : cap;
}

}  // namespace msk::internal
