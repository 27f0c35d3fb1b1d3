#pragma once
/// @file
/// Natural cubic spline interpolation of multi-channel samples: in libphri for resampling one
/// clock onto another (thesis §4.5: 125 Hz wrench onto the 100 Hz robot clock, and observed forces
/// onto the pHRIP sample count) and for smooth derivatives of sampled joint trajectories; in
/// libmsk for a model's NaturalCubicSpline functions, whose piece coefficients are made from the
/// knot second derivatives solved here (msk/model/function.hpp).
///
/// Natural end conditions (zero second derivative at both ends): S''(t_0) = S''(t_{n-1}) = 0.
/// Between knots t_k and t_{k+1}, with h = t_{k+1} − t_k and second derivatives M_k,
///   S(t) = A y_k + B y_{k+1} + ((A³ − A) M_k + (B³ − B) M_{k+1}) h²/6,  A = (t_{k+1} − t)/h, B = 1 − A,
/// and the M_k solve the tridiagonal system
///   h_{k−1} M_{k−1} + 2 (h_{k−1} + h_k) M_k + h_k M_{k+1} = 6 ((y_{k+1} − y_k)/h_k − (y_k − y_{k−1})/h_{k−1}).

#include <Eigen/Core>

namespace base {

class NaturalCubicSpline {
 public:
  /// Knots t (strictly increasing, at least 2) and values y (t.size() x channels).
  /// Throws std::invalid_argument otherwise.
  NaturalCubicSpline(const Eigen::Ref<const Eigen::VectorXd>& t, const Eigen::Ref<const Eigen::MatrixXd>& y);

  int num_channels() const { return static_cast<int>(y_.cols()); }
  double start() const { return t_[0]; }
  double end() const { return t_[t_.size() - 1]; }

  /// Value (derivative = 0), first or second time derivative of every channel at t, into out
  /// (size num_channels). t outside [start, end] is an error: resampling never extrapolates.
  void Evaluate(double t, int derivative, Eigen::Ref<Eigen::RowVectorXd> out) const;

  /// Evaluate at each time of `times` (rows of the result).
  Eigen::MatrixXd Sample(const Eigen::Ref<const Eigen::VectorXd>& times, int derivative = 0) const;

  /// The second derivatives M_k at the knots (t.size() x channels; zero at both ends).
  const Eigen::MatrixXd& second_derivatives() const { return M_; }

 private:
  Eigen::VectorXd t_;
  Eigen::MatrixXd y_, M_;  // values and second derivatives at the knots
};

}  // namespace base
