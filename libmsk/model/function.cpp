#include "msk/model/function.hpp"

#include <algorithm>
#include <stdexcept>

#include "base/numeric/natural_cubic_spline.hpp"

namespace msk {
namespace {

void CheckKnots(const char* what, const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(x.size()) + " x values but " +
                                std::to_string(y.size()) + " y values");
  if (x.size() < 2) throw std::invalid_argument(std::string(what) + ": needs at least 2 knots, got " + std::to_string(x.size()));
  for (size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      throw std::invalid_argument(std::string(what) + ": x values must increase strictly (x[" + std::to_string(i) +
                                  "] = " + std::to_string(x[i]) + ")");
}

// [FMM 1977] SPLINE: solves the tridiagonal system for the second-derivative terms with end
// conditions that match the third derivatives of the cubics through the first and last four
// knots (with three knots those terms vanish). Writes b, c, d such that on [x_i, x_i+1]
// y = y_i + b_i t + c_i t² + d_i t³.
void FmmCoefficients(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& b,
                     std::vector<double>& c, std::vector<double>& d) {
  const size_t n = x.size();
  b.assign(n, 0.0);
  c.assign(n, 0.0);
  d.assign(n, 0.0);
  if (n == 2) {
    b[0] = b[1] = (y[1] - y[0]) / (x[1] - x[0]);
    return;
  }
  const size_t last = n - 1;
  // h_i in d, diagonal in b, right-hand side (divided differences) in c.
  d[0] = x[1] - x[0];
  c[1] = (y[1] - y[0]) / d[0];
  for (size_t i = 1; i < last; ++i) {
    d[i] = x[i + 1] - x[i];
    b[i] = 2.0 * (d[i - 1] + d[i]);
    c[i + 1] = (y[i + 1] - y[i]) / d[i];
    c[i] = c[i + 1] - c[i];
  }
  b[0] = -d[0];
  b[last] = -d[last - 1];
  c[0] = 0.0;
  c[last] = 0.0;
  if (n > 3) {
    // Third divided differences at both ends.
    c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0]);
    c[last] = c[last - 1] / (x[last] - x[n - 3]) - c[n - 3] / (x[last - 1] - x[n - 4]);
    c[0] = c[0] * d[0] * d[0] / (x[3] - x[0]);
    c[last] = -c[last] * d[last - 1] * d[last - 1] / (x[last] - x[n - 4]);
  }
  for (size_t i = 1; i < n; ++i) {  // elimination
    const double t = d[i - 1] / b[i - 1];
    b[i] -= t * d[i - 1];
    c[i] -= t * c[i - 1];
  }
  c[last] /= b[last];  // back substitution
  for (size_t k = last; k-- > 0;) c[k] = (c[k] - d[k] * c[k + 1]) / b[k];
  b[last] = (y[last] - y[last - 1]) / d[last - 1] + d[last - 1] * (c[last - 1] + 2.0 * c[last]);
  for (size_t i = 0; i < last; ++i) {
    b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] *= 3.0;
  }
  c[last] *= 3.0;
  d[last] = d[last - 1];
}

// Natural cubic spline: second derivative zero at both ends. The knot second derivatives M_i
// come from the toolkit's one natural spline (base/numeric/natural_cubic_spline.hpp, its
// tridiagonal system); the pieces are then written in the same coefficients as above.
void NaturalCoefficients(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& b,
                         std::vector<double>& c, std::vector<double>& d) {
  const size_t n = x.size();
  const Eigen::Index rows = static_cast<Eigen::Index>(n);
  const base::NaturalCubicSpline spline(Eigen::Map<const Eigen::VectorXd>(x.data(), rows), Eigen::Map<const Eigen::MatrixXd>(y.data(), rows, 1));
  const Eigen::MatrixXd& m = spline.second_derivatives();
  b.assign(n, 0.0);
  c.assign(n, 0.0);
  d.assign(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const double h = x[i + 1] - x[i];
    b[i] = (y[i + 1] - y[i]) / h - h * (2.0 * m(k, 0) + m(k + 1, 0)) / 6.0;
    c[i] = m(k, 0) / 2.0;
    d[i] = (m(k + 1, 0) - m(k, 0)) / (6.0 * h);
  }
  b[n - 1] = b[n - 2] + 2.0 * c[n - 2] * (x[n - 1] - x[n - 2]) + 3.0 * d[n - 2] * (x[n - 1] - x[n - 2]) * (x[n - 1] - x[n - 2]);
}

// Index of the piece holding x (x within [x_0, x_n]).
size_t Piece(const std::vector<double>& knots, double x) {
  const auto it = std::upper_bound(knots.begin(), knots.end(), x);
  size_t k = static_cast<size_t>(it - knots.begin());
  k = k == 0 ? 0 : k - 1;
  return std::min(k, knots.size() - 2);
}

}  // namespace

Function Function::Constant(double value) {
  auto d = std::make_shared<Data>();
  d->kind = Kind::kConstant;
  d->intercept = value;
  return Function(d);
}

Function Function::Linear(double slope, double intercept) {
  auto d = std::make_shared<Data>();
  d->kind = Kind::kLinear;
  d->slope = slope;
  d->intercept = intercept;
  return Function(d);
}

Function Function::Spline(Kind kind, std::vector<double> x, std::vector<double> y) {
  CheckKnots(to_string(kind), x, y);
  auto d = std::make_shared<Data>();
  d->kind = kind;
  if (kind == Kind::kSimmSpline)
    FmmCoefficients(x, y, d->b, d->c, d->d);
  else if (kind == Kind::kNaturalCubicSpline)
    NaturalCoefficients(x, y, d->b, d->c, d->d);
  d->x = std::move(x);
  d->y = std::move(y);
  return Function(d);
}

Function Function::SimmSpline(std::vector<double> x, std::vector<double> y) {
  return Spline(Kind::kSimmSpline, std::move(x), std::move(y));
}

Function Function::NaturalCubicSpline(std::vector<double> x, std::vector<double> y) {
  return Spline(Kind::kNaturalCubicSpline, std::move(x), std::move(y));
}

Function Function::PiecewiseLinear(std::vector<double> x, std::vector<double> y) {
  return Spline(Kind::kPiecewiseLinear, std::move(x), std::move(y));
}

Function Function::Polynomial(std::vector<double> coefficients) {
  if (coefficients.empty()) throw std::invalid_argument("PolynomialFunction: no coefficients");
  auto d = std::make_shared<Data>();
  d->kind = Kind::kPolynomial;
  d->y = std::move(coefficients);
  return Function(d);
}

Function Function::Multiplier(const Function& inner, double scale) {
  auto d = std::make_shared<Data>();
  d->kind = Kind::kMultiplier;
  d->slope = scale;
  d->inner = std::make_shared<const Function>(inner);
  return Function(d);
}

bool Function::IsIdentity() const { return data_->kind == Kind::kLinear && data_->slope == 1.0 && data_->intercept == 0.0; }

bool Function::IsUnitSlopeLinear() const { return data_->kind == Kind::kLinear && (data_->slope == 1.0 || data_->slope == -1.0); }

double Function::Value(double x) const {
  const Data& f = *data_;
  switch (f.kind) {
    case Kind::kConstant: return f.intercept;
    case Kind::kLinear: return f.slope * x + f.intercept;
    case Kind::kMultiplier: return f.slope * f.inner->Value(x);
    case Kind::kPolynomial: {
      double v = 0;
      for (double c : f.y) v = v * x + c;  // Horner
      return v;
    }
    case Kind::kPiecewiseLinear: {
      const size_t k = Piece(f.x, x);
      return f.y[k] + (x - f.x[k]) * (f.y[k + 1] - f.y[k]) / (f.x[k + 1] - f.x[k]);
    }
    case Kind::kSimmSpline:
    case Kind::kNaturalCubicSpline: {
      if (x < f.x.front()) return f.y.front() + (x - f.x.front()) * f.b.front();
      if (x > f.x.back()) return f.y.back() + (x - f.x.back()) * f.b.back();
      const size_t k = Piece(f.x, x);
      const double t = x - f.x[k];
      return f.y[k] + t * (f.b[k] + t * (f.c[k] + t * f.d[k]));
    }
  }
  return 0.0;
}

double Function::Derivative(double x) const {
  const Data& f = *data_;
  switch (f.kind) {
    case Kind::kConstant: return 0.0;
    case Kind::kLinear: return f.slope;
    case Kind::kMultiplier: return f.slope * f.inner->Derivative(x);
    case Kind::kPolynomial: {
      double v = 0;
      const size_t n = f.y.size();
      for (size_t i = 0; i + 1 < n; ++i) v = v * x + f.y[i] * static_cast<double>(n - 1 - i);
      return v;
    }
    case Kind::kPiecewiseLinear: {
      const size_t k = Piece(f.x, x);
      return (f.y[k + 1] - f.y[k]) / (f.x[k + 1] - f.x[k]);
    }
    case Kind::kSimmSpline:
    case Kind::kNaturalCubicSpline: {
      if (x < f.x.front()) return f.b.front();
      if (x > f.x.back()) return f.b.back();
      const size_t k = Piece(f.x, x);
      const double t = x - f.x[k];
      return f.b[k] + t * (2.0 * f.c[k] + 3.0 * t * f.d[k]);
    }
  }
  return 0.0;
}

double Function::SecondDerivative(double x) const {
  const Data& f = *data_;
  switch (f.kind) {
    case Kind::kConstant:
    case Kind::kLinear:
    case Kind::kPiecewiseLinear: return 0.0;
    case Kind::kMultiplier: return f.slope * f.inner->SecondDerivative(x);
    case Kind::kPolynomial: {
      double v = 0;
      const size_t n = f.y.size();
      for (size_t i = 0; i + 2 < n; ++i) {
        const double p = static_cast<double>(n - 1 - i);
        v = v * x + f.y[i] * p * (p - 1.0);
      }
      return v;
    }
    case Kind::kSimmSpline:
    case Kind::kNaturalCubicSpline: {
      if (x < f.x.front() || x > f.x.back()) return 0.0;
      const size_t k = Piece(f.x, x);
      return 2.0 * f.c[k] + 6.0 * (x - f.x[k]) * f.d[k];
    }
  }
  return 0.0;
}

const char* to_string(Function::Kind kind) {
  switch (kind) {
    case Function::Kind::kConstant: return "Constant";
    case Function::Kind::kLinear: return "LinearFunction";
    case Function::Kind::kSimmSpline: return "SimmSpline";
    case Function::Kind::kNaturalCubicSpline: return "NaturalCubicSpline";
    case Function::Kind::kPolynomial: return "PolynomialFunction";
    case Function::Kind::kMultiplier: return "MultiplierFunction";
    case Function::Kind::kPiecewiseLinear: return "PiecewiseLinearFunction";
  }
  return "?";
}

}  // namespace msk
