#include "phri/assess/student_t.hpp"

#include <cmath>
#include <stdexcept>

namespace phri {
namespace {

// Continued fraction of I_x(a, b) divided by its prefactor, by the modified Lentz method:
// terms d_{2k} = k(b−k)x/((a+2k−1)(a+2k)), d_{2k+1} = −(a+k)(a+b+k)x/((a+2k)(a+2k+1)).
double Fraction(double a, double b, double x) {
  const double tiny = 1e-300;
  auto fix = [&](double v) { return std::abs(v) < tiny ? tiny : v; };
  double c = 1, d = 1 / fix(1 - (a + b) * x / (a + 1)), h = d;
  for (int k = 1; k < 10000; ++k) {
    for (int odd = 0; odd < 2; ++odd) {
      const double term = odd == 0 ? k * (b - k) * x / ((a + 2 * k - 1) * (a + 2 * k))
                                   : -(a + k) * (a + b + k) * x / ((a + 2 * k) * (a + 2 * k + 1));
      d = 1 / fix(1 + term * d);
      c = fix(1 + term / c);
      h *= c * d;
      if (odd == 1 && std::abs(c * d - 1) < 1e-16) return h;
    }
  }
  throw std::runtime_error("Student t: continued fraction did not converge");
}

double IncompleteBeta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front = std::exp(a * std::log(x) + b * std::log1p(-x) + std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b));
  return x < (a + 1) / (a + b + 2) ? front * Fraction(a, b, x) / a : 1 - front * Fraction(b, a, 1 - x) / b;
}

}  // namespace

double StudentTTwoSided(double t, double dof) {
  if (!(dof > 0)) throw std::invalid_argument("Student t: degrees of freedom must be positive");
  if (std::isinf(t)) return 0;
  if (std::isnan(t)) return t;  // 0/0 (no spread and no difference): the test is undefined
  return IncompleteBeta(dof / 2, 0.5, dof / (dof + t * t));
}

}  // namespace phri
