#include "msk/muscle/thelen_curves.hpp"

#include <cmath>

namespace msk {

ThelenParameters ThelenParametersFrom(const Muscle& m) {
  ThelenParameters p;
  p.max_isometric_force = m.max_isometric_force;
  p.optimal_fiber_length = m.optimal_fiber_length;
  p.tendon_slack_length = m.tendon_slack_length;
  p.pennation_angle_at_optimal = m.pennation_angle_at_optimal;
  p.max_contraction_velocity = m.max_contraction_velocity;
  p.tendon_strain = m.settings.get(MuscleProperty::kTendonStrainAtMaxForce, p.tendon_strain);
  p.muscle_strain = m.settings.get(MuscleProperty::kMuscleStrainAtMaxForce, p.muscle_strain);
  p.shape_active = m.settings.get(MuscleProperty::kActiveShape, p.shape_active);
  p.shape_passive = m.settings.get(MuscleProperty::kPassiveShape, p.shape_passive);
  p.af = m.settings.get(MuscleProperty::kForceVelocityShape, p.af);
  p.flen = m.settings.get(MuscleProperty::kLengtheningForce, p.flen);
  return p;
}

double ThelenActiveForceLength(const ThelenParameters& p, double l) {
  return std::exp(-(l - 1) * (l - 1) / p.shape_active);  // eq 3
}

double ThelenPassiveForceLength(const ThelenParameters& p, double l) {
  // eq 2; below the optimal length it would turn negative — a slack fibre pushes nothing.
  if (l <= 1) return 0;
  return (std::exp(p.shape_passive * (l - 1) / p.muscle_strain) - 1) / (std::exp(p.shape_passive) - 1);
}

double ThelenTendonForce(const ThelenParameters& p, double e) {
  if (e <= 0) return 0;
  const double k_toe = 3, f_toe = 0.33, e_toe = 0.609 * p.tendon_strain, k_lin = 1.712 / p.tendon_strain;  // eq 1
  if (e <= e_toe) return f_toe / (std::exp(k_toe) - 1) * (std::exp(k_toe * e / e_toe) - 1);
  return k_lin * (e - e_toe) + f_toe;
}

double ThelenForceVelocity(const ThelenParameters& p, double v) {
  if (v <= 0) return std::max(0.0, (1 + v) / (1 - v / p.af));  // eq 6, shortening, solved for the force
  const double c = (2 + 2 / p.af) / (p.flen - 1);
  return (1 + c * v * p.flen) / (1 + c * v);
}

}  // namespace msk
