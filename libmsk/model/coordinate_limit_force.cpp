#include "msk/model/coordinate_limit_force.hpp"

#include <cmath>

namespace msk {
namespace {

// Simbody's Function::Step(y0, y1, x0, x1): y0 before x0, y1 after x1, the quintic between.
double Step(double y0, double y1, double x0, double x1, double x) {
  if (x <= x0) return y0;
  if (x >= x1) return y1;
  const double s = (x - x0) / (x1 - x0);
  return y0 + (y1 - y0) * s * s * s * (10 + s * (6 * s - 15));
}

}  // namespace

double CoordinateLimitForce::Force(double q, double qdot) const {
  const double K_up = Step(0.0, k_upper, q_upper, q_upper + transition, q);
  const double K_low = Step(k_lower, 0.0, q_lower - transition, q_lower, q);
  const double f_up = -K_up * (q - q_upper), f_low = K_low * (q_lower - q);
  const double f_damp = -damping * ((k_upper != 0 ? K_up / k_upper : 0) + (k_lower != 0 ? K_low / k_lower : 0)) * qdot;
  return f_up + f_low + f_damp;
}

}  // namespace msk
