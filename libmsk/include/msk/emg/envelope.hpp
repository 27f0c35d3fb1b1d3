#pragma once
/// @file
/// sEMG intensity (docs/requirements.md §7, thesis §5.3.4): full-wave rectification, the linear envelope
/// (a zero-phase low-pass of the rectified signal, 4th order at 4 Hz by default), trimming the
/// ends where the filter and the trial's partial phases distort it, and RMS intensity in
/// sliding windows.

#include <Eigen/Core>

namespace msk {

/// |x|, sample by sample.
Eigen::VectorXd Rectify(const Eigen::Ref<const Eigen::VectorXd>& x);

struct EnvelopeSettings {
  int order = 4;
  double cutoff_hz = 4;
};

/// FiltFilt(Butterworth low-pass, Rectify(x)) at sampling rate fs.
Eigen::VectorXd LinearEnvelope(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const EnvelopeSettings& s = {});

/// The sample range [first, first + count) left after dropping `seconds` at both ends.
struct SampleRange {
  int first = 0;
  int count = 0;
};
SampleRange TrimEnds(int num_samples, double fs, double seconds);

/// RMS of the raw signal in windows of `window` samples every `hop` samples; only complete
/// windows: window w covers samples [w·hop, w·hop + window).
struct RmsWindows {
  Eigen::VectorXi start;  ///< first sample of each window
  Eigen::VectorXd rms;
};
RmsWindows SlidingRms(const Eigen::Ref<const Eigen::VectorXd>& x, int window, int hop);

}  // namespace msk
