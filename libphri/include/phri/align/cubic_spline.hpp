#pragma once
/// @file
/// phri's name for the natural cubic spline that resamples clocks (libbase: base/numeric/natural_cubic_spline.hpp).

#include "base/numeric/natural_cubic_spline.hpp"

namespace phri {

using base::NaturalCubicSpline;

}  // namespace phri
