#pragma once
/// @file
/// msk's names for causal and zero-phase filtering (libbase: base/signal/linear_filter.hpp).

#include "base/signal/linear_filter.hpp"
#include "msk/emg/butterworth.hpp"

namespace msk {

using base::Lfilter;
using base::LfilterSteadyState;
using base::FiltFilt;

}  // namespace msk
