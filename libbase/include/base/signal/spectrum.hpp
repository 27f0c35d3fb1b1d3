#pragma once
/// @file
/// Power spectra for muscle fatigue (docs/requirements.md §7, thesis §5.5.1): Welch's averaged periodogram,
/// Gaussian smoothing of a spectrum, and the mean and peak frequencies of a spectrum.

#include <Eigen/Core>

namespace base {

struct WelchSettings {
  int segment_length = 256;
  int overlap = 128;
};

struct PowerSpectrum {
  Eigen::VectorXd frequency;  ///< Hz, segment_length/2 + 1 bins
  Eigen::VectorXd density;    ///< one-sided power spectral density, units²/Hz
  int segments = 0;
};

/// Welch (1967): segments of L samples every L − overlap samples (the tail that does not fill
/// a segment is ignored), each with its mean removed and multiplied by the periodic Hann window
/// w[n] = ½ − ½cos(2πn/L); P = mean_k |DFT(w·seg_k)|² / (fs Σw²), doubled in every bin but DC
/// and (for even L) Nyquist. Throws std::invalid_argument if x is shorter than one segment.
PowerSpectrum WelchPsd(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const WelchSettings& s = {});

/// Gaussian smoothing with standard deviation sigma (samples) and radius ⌊truncate·sigma + ½⌋,
/// weights exp(−k²/2σ²) normalised to 1, ends extended by half-sample symmetric reflection
/// (… x₁ x₀ | x₀ x₁ …) — SciPy's gaussian_filter1d with its defaults.
Eigen::VectorXd GaussianSmooth(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma, double truncate = 4.0);

/// MATLAB-style smoothdata(x, 'gaussian', window): `window` taps at offsets
/// −⌊window/2⌋ … ⌈window/2⌉ − 1, σ = window/5, and at the ends only existing samples, with the
/// weights renormalised ('shrink'). Not checked against MATLAB itself.
Eigen::VectorXd WindowedGaussianSmooth(const Eigen::Ref<const Eigen::VectorXd>& x, int window);

/// Σ f S / Σ S over all bins.
double MeanFrequency(const Eigen::Ref<const Eigen::VectorXd>& f, const Eigen::Ref<const Eigen::VectorXd>& S);
/// f at the first maximum of S.
double PeakFrequency(const Eigen::Ref<const Eigen::VectorXd>& f, const Eigen::Ref<const Eigen::VectorXd>& S);

/// Split n samples into `parts` nearly equal consecutive ranges, the first n mod parts one
/// sample longer (NumPy's array_split): starts and lengths.
struct Split {
  Eigen::VectorXi start, length;
};
Split SplitEvenly(int n, int parts);

}  // namespace base
