#pragma once
/// @file
/// Discrete Fourier transform of any length by mixed-radix Cooley–Tukey decimation in time
/// (Cooley & Tukey 1965): for N = p·m, X[k] = Σ_r W_N^{rk} X_r[k mod m], X_r the length-m DFT
/// of x[r], x[r + p], …; prime lengths fall back to the direct sum. Twiddles are evaluated
/// directly (no recurrences), so the error stays at round-off × log N.

#include <Eigen/Core>
#include <complex>

namespace base {

using ComplexVector = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 1>;

/// X[k] = Σ_n x[n] e^{−2πi kn/N}, k = 0…N−1.
ComplexVector Dft(const Eigen::Ref<const ComplexVector>& x);

/// The one-sided transform of a real signal: bins k = 0…floor(N/2).
ComplexVector RealDft(const Eigen::Ref<const Eigen::VectorXd>& x);

/// Frequencies of RealDft's bins: k·fs/N.
Eigen::VectorXd RealDftFrequencies(int n, double fs);

}  // namespace base
