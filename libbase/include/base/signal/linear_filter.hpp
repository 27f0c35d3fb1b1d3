#pragma once
/// @file
/// Applying a transfer function to a sampled signal: causal filtering in the transposed
/// direct form II, its steady-state initial conditions, and zero-phase forward–backward
/// filtering with odd-reflection padding (the conventions of SciPy's lfilter, lfilter_zi and
/// filtfilt, so that envelopes agree with SciPy to round-off).

#include <Eigen/Core>

#include "base/signal/butterworth.hpp"

namespace base {

/// y = filter(b, a, x) from the delay state `state` (size max(len a, len b) − 1; zero when
/// empty). Transposed direct form II, with a normalised so that a[0] = 1:
///   y[n] = b0 x[n] + s0,  s_i ← b_{i+1} x[n] − a_{i+1} y[n] + s_{i+1}.
Eigen::VectorXd Lfilter(const TransferFunction& tf, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& state = Eigen::VectorXd());

/// The state that makes the filter's response to a unit step constant from the first sample:
/// (I − Aᵀ) s = b[1:] − a[1:] b0, A the companion matrix of a.
Eigen::VectorXd LfilterSteadyState(const TransferFunction& tf);

/// Zero-phase filtering: extend x by `pad` samples at each end by odd reflection
/// (2x₀ − x_{k}, 2x_{N−1} − x_{N−1−k}), filter forward from the steady state scaled by the
/// first sample, filter the reversed result the same way, reverse and drop the padding.
/// pad < 0 means 3·max(len a, len b) (SciPy's default). Throws std::invalid_argument when x
/// has no more than `pad` samples.
Eigen::VectorXd FiltFilt(const TransferFunction& tf, const Eigen::Ref<const Eigen::VectorXd>& x, int pad = -1);

}  // namespace base
