#pragma once
/// @file
/// msk's names for the discrete Fourier transform (libbase: base/signal/fft.hpp).

#include "base/signal/fft.hpp"

namespace msk {

using base::ComplexVector;
using base::Dft;
using base::RealDft;
using base::RealDftFrequencies;

}  // namespace msk
