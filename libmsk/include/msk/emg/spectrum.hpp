#pragma once
/// @file
/// msk's names for the power spectra of the fatigue analysis (libbase: base/signal/spectrum.hpp).

#include "base/signal/spectrum.hpp"

namespace msk {

using base::WelchSettings;
using base::PowerSpectrum;
using base::WelchPsd;
using base::GaussianSmooth;
using base::WindowedGaussianSmooth;
using base::MeanFrequency;
using base::PeakFrequency;
using base::Split;
using base::SplitEvenly;

}  // namespace msk
