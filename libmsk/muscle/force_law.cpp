#include "msk/muscle/force_law.hpp"

#include <algorithm>
#include <cmath>

namespace msk {

MuscleForceCoefficients IdealForce(const MillardMuscle& m) { return {m.max_isometric_force, 0.0}; }

MuscleForceCoefficients ForceLengthVelocityForce(const MillardMuscle& m, double l_mt, double v_mt) {
  const double h = m.thickness();
  const double x = std::max(l_mt - m.tendon_slack_length, std::sqrt(std::max(std::pow(m.min_fiber_length(), 2) - h * h, 0.0)));
  const double l = std::sqrt(x * x + h * h), cos_a = x / l;
  const double v = v_mt * cos_a;  // d/dt sqrt(x² + h²) = x ẋ / l with ẋ = v_MT
  const MuscleState s = FiberStateAt(m, l, v, 1.0, l_mt);
  // FiberStateAt's passive part includes damping; the bound uses the elastic part only.
  const double F0 = m.max_isometric_force;
  return {s.active_fiber_force * cos_a, F0 * m.fiber_force_length.Value(l / m.optimal_fiber_length) * cos_a};
}

}  // namespace msk
