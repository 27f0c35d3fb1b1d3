#pragma once
// The worst of a running figure and a new one, NaN-aware: std::max(worst, d) keeps `worst`
// when d is NaN, so a comparison that produced NaN would pass as agreement. Here a NaN on
// either side makes the result NaN, and any `CHECK(worst < tol)` then fails.

#include <cmath>
#include <initializer_list>
#include <limits>

namespace test {

inline double Worst(double worst, double d) {
  if (std::isnan(worst) || std::isnan(d)) return std::numeric_limits<double>::quiet_NaN();
  return d > worst ? d : worst;
}

/// The worst of several figures, NaN if any is NaN.
inline double Worst(std::initializer_list<double> figures) {
  double w = -std::numeric_limits<double>::infinity();
  for (double d : figures) w = Worst(w, d);
  return w;
}

}  // namespace test
