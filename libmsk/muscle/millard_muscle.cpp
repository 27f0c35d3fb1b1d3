#include "msk/muscle/millard_muscle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "muscle/internal/tendon_equilibrium.hpp"

namespace msk {

double MillardMuscle::thickness() const { return optimal_fiber_length * std::sin(pennation_angle_at_optimal); }

double MillardMuscle::min_fiber_length() const {
  const double min_active = active_force_length.x_min() * optimal_fiber_length;
  const double min_pennated = thickness() / std::sin(max_pennation_angle);
  return std::max(min_active, min_pennated);
}

MillardMuscle MillardMuscleFrom(const Muscle& d) {
  MillardMuscle m;
  m.name = d.name;
  m.max_isometric_force = d.max_isometric_force;
  m.optimal_fiber_length = d.optimal_fiber_length;
  m.tendon_slack_length = d.tendon_slack_length;
  m.pennation_angle_at_optimal = d.pennation_angle_at_optimal;
  m.max_contraction_velocity = d.max_contraction_velocity;
  m.fiber_damping = d.settings.get(MuscleProperty::kFiberDamping, 0.1);  // OpenSim's defaults
  m.max_pennation_angle = d.settings.get(MuscleProperty::kMaxPennationAngle, std::acos(0.1));
  m.rigid_tendon = d.ignore_tendon_compliance;
  m.active_force_length = ActiveForceLengthCurve(ActiveForceLengthFrom(d.millard_curves.active_force_length));
  m.force_velocity = ForceVelocityCurve(ForceVelocityFrom(d.millard_curves.force_velocity));
  m.fiber_force_length = FiberForceLengthCurve(FiberForceLengthFrom(d.millard_curves.fiber_force_length));
  m.tendon_force_length = TendonForceLengthCurve(TendonForceLengthFrom(d.millard_curves.tendon_force_length));
  return m;
}

MuscleState FiberStateAt(const MillardMuscle& m, double l, double v, double a, double l_mt) {
  MuscleState s;
  const double F0 = m.max_isometric_force, lo = m.optimal_fiber_length;
  s.fiber_length = l;
  s.norm_fiber_length = l / lo;
  const double h = m.thickness();
  s.pennation_angle = std::asin(std::clamp(h / l, 0.0, 1.0));  // constant thickness: l sin α = h
  s.fiber_velocity = v;
  const double vn = v / (lo * m.max_contraction_velocity);
  s.active_force_length_multiplier = m.active_force_length.Value(s.norm_fiber_length);
  s.force_velocity_multiplier = m.force_velocity.Value(vn);
  s.active_fiber_force = F0 * a * s.active_force_length_multiplier * s.force_velocity_multiplier;
  s.passive_fiber_force = F0 * (m.fiber_force_length.Value(s.norm_fiber_length) + m.fiber_damping * vn);
  s.fiber_force_along_tendon = (s.active_fiber_force + s.passive_fiber_force) * std::cos(s.pennation_angle);
  s.tendon_length = l_mt - l * std::cos(s.pennation_angle);
  s.tendon_force = m.rigid_tendon ? s.fiber_force_along_tendon
                                  : F0 * m.tendon_force_length.Value(s.tendon_length / m.tendon_slack_length);
  s.residual = s.tendon_force - s.fiber_force_along_tendon;
  return s;
}

MuscleState SolveStaticEquilibrium(const MillardMuscle& m, double l_mt, double a) {
  if (!(l_mt > 0) || !(m.optimal_fiber_length > 0) || !(m.tendon_slack_length > 0))
    throw std::invalid_argument("muscle " + m.name + ": lengths must be positive");
  const double h = m.thickness(), l_min = m.min_fiber_length();
  const double x_min = std::sqrt(std::max(l_min * l_min - h * h, 0.0));  // shortest fibre, along the tendon
  auto at = [&](double x) { return FiberStateAt(m, std::sqrt(x * x + h * h), 0.0, a, l_mt); };
  if (m.rigid_tendon) {
    const double x = l_mt - m.tendon_slack_length;
    MuscleState s = at(std::max(x, x_min));
    s.at_min_fiber_length = x <= x_min;
    s.tendon_length = m.tendon_slack_length;
    s.residual = 0;
    return s;
  }
  return internal::SolveTendonEquilibrium(at, x_min, std::max(l_mt - m.tendon_slack_length, x_min), 1e-12 * m.max_isometric_force, l_mt);
}

}  // namespace msk
