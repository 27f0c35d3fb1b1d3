#pragma once
/// @file
/// msk's names for the Butterworth design the EMG envelope uses (libbase: base/signal/butterworth.hpp).

#include "base/signal/butterworth.hpp"

namespace msk {

using base::TransferFunction;
using base::FilterBand;
using base::ParseFilterBand;
using base::DesignButterworth;

}  // namespace msk
