#pragma once
/// @file
/// Digital Butterworth filter design (docs/requirements.md §7: 4th-order low-pass at 4 Hz for the linear
/// envelope), any order, low-, high-, band-pass and band-stop, as a transfer function
/// b(z)/a(z) with a[0] = 1.
///
/// Method (Butterworth 1930; the bilinear transform, Oppenheim & Schafer, "Discrete-Time
/// Signal Processing", §7.1.2): the analogue prototype has its N poles on the unit circle,
/// p_k = −exp(iπ(2k − N + 1)/(2N)), k = 0…N−1; the band edges are pre-warped,
/// ω = 2 f_s' tan(π W / f_s') with W the edge as a fraction of Nyquist and f_s' = 2; the
/// prototype is moved to the band by s → s/ω (low), ω/s (high), (s² + ω₀²)/(s B) (band-pass)
/// or its reciprocal (band-stop); then z = (2f_s' + s)/(2f_s' − s) maps it to the z-plane, every
/// missing zero going to z = −1 (or to the band's image), and the gain is fixed by the products
/// of (2f_s' − z_k) and (2f_s' − p_k). The polynomial coefficients come from the roots.

#include <Eigen/Core>
#include <string>

namespace base {

struct TransferFunction {
  Eigen::VectorXd b;  ///< numerator, b[0] z⁰ + b[1] z⁻¹ + …
  Eigen::VectorXd a;  ///< denominator, a[0] = 1
};

enum class FilterBand { kLowPass, kHighPass, kBandPass, kBandStop };
/// "low"/"lowpass", "high"/"highpass", "bandpass" or "bandstop"; throws std::invalid_argument
/// naming them for anything else.
FilterBand ParseFilterBand(const std::string& name);

/// Butterworth design of `order` ≥ 1 for sampling rate fs (Hz). Low/high-pass take
/// cutoff_low only; band-pass/-stop take the band [cutoff_low, cutoff_high]. Throws
/// std::invalid_argument when an edge is not strictly inside (0, fs/2) — "the sampling rate is
/// too low for the filter" — or the band is empty.
TransferFunction DesignButterworth(int order, FilterBand band, double fs, double cutoff_low, double cutoff_high = 0);

}  // namespace base
