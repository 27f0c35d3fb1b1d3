#include "msk/muscle/thelen_muscle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "muscle/internal/tendon_equilibrium.hpp"

namespace msk {
namespace {

MuscleState ThelenStateAt(const ThelenParameters& p, double x, double a, double l_mt) {
  MuscleState s;
  const double lo = p.optimal_fiber_length, h = lo * std::sin(p.pennation_angle_at_optimal), F0 = p.max_isometric_force;
  s.fiber_length = std::sqrt(x * x + h * h);
  s.norm_fiber_length = s.fiber_length / lo;
  s.pennation_angle = std::atan2(h, x);
  s.active_force_length_multiplier = ThelenActiveForceLength(p, s.norm_fiber_length);
  s.force_velocity_multiplier = 1;
  s.active_fiber_force = F0 * a * s.active_force_length_multiplier;
  s.passive_fiber_force = F0 * ThelenPassiveForceLength(p, s.norm_fiber_length);
  s.fiber_force_along_tendon = (s.active_fiber_force + s.passive_fiber_force) * x / s.fiber_length;
  s.tendon_length = l_mt - x;
  s.tendon_force = F0 * ThelenTendonForce(p, s.tendon_length / p.tendon_slack_length - 1);
  s.residual = s.tendon_force - s.fiber_force_along_tendon;
  return s;
}

}  // namespace

MuscleState SolveStaticEquilibrium(const ThelenParameters& p, double l_mt, double a) {
  if (!(l_mt > 0) || !(p.optimal_fiber_length > 0) || !(p.tendon_slack_length > 0))
    throw std::invalid_argument("Thelen muscle: lengths must be positive");
  const double lo = 0.01 * p.optimal_fiber_length;
  return internal::SolveTendonEquilibrium([&](double x) { return ThelenStateAt(p, x, a, l_mt); }, lo, std::max(l_mt - p.tendon_slack_length, lo),
                                          1e-12 * p.max_isometric_force, l_mt);
}

}  // namespace msk
