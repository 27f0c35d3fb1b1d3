#pragma once
/// @file
/// The scalar functions OpenSim models use for joint transforms, coordinate couplers and
/// moving path points: y = f(x) with first and second derivatives.
///
/// References
/// - [FMM 1977] G. E. Forsythe, M. A. Malcolm, C. B. Moler, "Computer Methods for
///   Mathematical Computations", Prentice-Hall 1977, §4.4 (subroutine SPLINE): the cubic
///   spline whose end conditions match the third derivative of the cubic through the four
///   nearest knots. OpenSim's SimmSpline (inherited from SIMM) is this spline.

#include <memory>
#include <string>
#include <vector>

namespace msk {

/// An immutable function of one variable. Copies share their data, so a Model holding many
/// of them is cheap to copy and safe to share across threads.
class Function {
 public:
  enum class Kind { kConstant, kLinear, kSimmSpline, kNaturalCubicSpline, kPolynomial, kMultiplier, kPiecewiseLinear };

  /// y = value.
  static Function Constant(double value);
  /// y = slope·x + intercept (OpenSim LinearFunction coefficients "slope intercept").
  static Function Linear(double slope, double intercept);
  /// [FMM 1977] spline through (x_i, y_i), x strictly increasing, ≥ 2 knots; two knots give
  /// the straight line. Outside [x_0, x_n] it continues along the end tangent (as OpenSim).
  static Function SimmSpline(std::vector<double> x, std::vector<double> y);
  /// Natural cubic spline (zero second derivative at both ends), linear beyond the ends.
  static Function NaturalCubicSpline(std::vector<double> x, std::vector<double> y);
  /// y = c_0 x^(n-1) + … + c_(n-1): coefficients from the highest power down, as OpenSim.
  static Function Polynomial(std::vector<double> coefficients);
  /// y = scale · inner(x).
  static Function Multiplier(const Function& inner, double scale);
  /// Straight lines between knots, continued along the first/last segment beyond the ends.
  static Function PiecewiseLinear(std::vector<double> x, std::vector<double> y);

  Function() : Function(Constant(0.0)) {}

  Kind kind() const { return data_->kind; }
  double Value(double x) const;
  double Derivative(double x) const;
  double SecondDerivative(double x) const;
  /// True for y = x exactly (LinearFunction 1 0): such an axis moves its coordinate 1:1.
  bool IsIdentity() const;
  /// True for a LinearFunction of slope exactly +1 or −1 (any intercept): what makes a
  /// CustomJoint axis a pure rotation or translation by its coordinate in OpenSim.
  bool IsUnitSlopeLinear() const;
  const std::vector<double>& knots_x() const { return data_->x; }
  const std::vector<double>& knots_y() const { return data_->y; }
  // What the factory was given, for writing the function back out (io/osim_writer.cpp).
  double slope() const { return data_->slope; }          ///< kLinear
  double intercept() const { return data_->intercept; }  ///< kLinear; kConstant: the value
  const std::vector<double>& coefficients() const { return data_->y; }  ///< kPolynomial, highest power first
  double scale() const { return data_->slope; }          ///< kMultiplier
  const Function& inner() const { return *data_->inner; }  ///< kMultiplier only

 private:
  struct Data {
    Kind kind = Kind::kConstant;
    std::vector<double> x, y;     // knots (splines, piecewise linear); coefficients (polynomial in y)
    std::vector<double> b, c, d;  // cubic pieces: y_i + b_i t + c_i t² + d_i t³, t = x - x_i
    double slope = 0, intercept = 0;  // linear; constant value in intercept; multiplier scale in slope
    std::shared_ptr<const Function> inner;
  };
  explicit Function(std::shared_ptr<const Data> d) : data_(std::move(d)) {}
  static Function Spline(Kind kind, std::vector<double> x, std::vector<double> y);
  std::shared_ptr<const Data> data_;
};

const char* to_string(Function::Kind kind);

}  // namespace msk
