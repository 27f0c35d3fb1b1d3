#include "msk/muscle/force_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace msk {

namespace {

// A Millard fibre on a rigid tendon: along the tendon x = l_MT − l_Ts (held where the fibre
// reaches its minimum length), the fibre l = √(x² + h²) at the constant parallelogram height h.
struct RigidTendonFibre {
  double length, cos_pennation;
};

RigidTendonFibre RigidTendonFibreOf(const MillardMuscle& m, double l_mt) {
  const double h = m.thickness();
  const double x = std::max(l_mt - m.tendon_slack_length, std::sqrt(std::max(std::pow(m.min_fiber_length(), 2) - h * h, 0.0)));
  const double l = std::sqrt(x * x + h * h);
  return {l, x / l};
}

}  // namespace

MuscleForceCoefficients IdealForce(const MillardMuscle& m) { return {m.max_isometric_force, 0.0}; }

MuscleForceCoefficients ForceLengthVelocityForce(const MillardMuscle& m, double l_mt, double v_mt) {
  const RigidTendonFibre f = RigidTendonFibreOf(m, l_mt);
  const double v = v_mt * f.cos_pennation;  // d/dt sqrt(x² + h²) = x ẋ / l with ẋ = v_MT
  const MuscleState s = FiberStateAt(m, f.length, v, 1.0, l_mt);
  // FiberStateAt's passive part includes damping; the bound uses the elastic part only.
  const double F0 = m.max_isometric_force;
  return {s.active_fiber_force * f.cos_pennation, F0 * m.fiber_force_length.Value(f.length / m.optimal_fiber_length) * f.cos_pennation};
}

MuscleForceCoefficients ForceLengthVelocityForce(const ThelenParameters& p, double l_mt, double v_mt) {
  const double lo = p.optimal_fiber_length, h = lo * std::sin(p.pennation_angle_at_optimal);
  const double x = std::max(l_mt - p.tendon_slack_length, 1e-3 * lo);  // fibre along the tendon, kept positive
  const double l = std::sqrt(x * x + h * h), cos_a = x / l;
  const double vn = v_mt * cos_a / (lo * p.max_contraction_velocity);  // l̇ = ẋ cos α with ẋ = v_MT
  const double F0 = p.max_isometric_force;
  return {F0 * ThelenActiveForceLength(p, l / lo) * ThelenForceVelocity(p, vn) * cos_a, F0 * ThelenPassiveForceLength(p, l / lo) * cos_a};
}

MuscleForceLaw::MuscleForceLaw(const Muscle& d)
    : name_(d.name), model_(d.model), max_isometric_force_(d.max_isometric_force) {
  if (model_ != MuscleModel::kThelen2003 && model_ != MuscleModel::kMillard2012Equilibrium)
    throw std::invalid_argument(std::string(to_string(model_)) + " '" + d.name +
                                "': its force-length-velocity law is not implemented (Millard2012EquilibriumMuscle and "
                                "Thelen2003Muscle are); lengths and moment arms work, forces do not");
  if (model_ == MuscleModel::kThelen2003) thelen_ = ThelenParametersFrom(d);
  else millard_ = MillardMuscleFrom(d);
}

MuscleForceCoefficients MuscleForceLaw::ForceLengthVelocity(double l_mt, double v_mt) const {
  return model_ == MuscleModel::kThelen2003 ? ForceLengthVelocityForce(thelen_, l_mt, v_mt) : ForceLengthVelocityForce(millard_, l_mt, v_mt);
}

MuscleForceCoefficients MuscleForceLaw::OpenSimOptimalForce(double l_mt, double v_mt) const {
  MuscleForceCoefficients c = ForceLengthVelocity(l_mt, v_mt);
  if (model_ == MuscleModel::kThelen2003) return c;
  c.active /= RigidTendonFibreOf(millard_, l_mt).cos_pennation;  // the fibre's force, not along the tendon
  return c;
}

MuscleForceCoefficients MuscleForceLaw::ForceLengthVelocityElastic(double l_mt, double v_mt) const {
  if (model_ == MuscleModel::kThelen2003 || millard_.rigid_tendon) return ForceLengthVelocity(l_mt, v_mt);
  const MuscleState relaxed = SolveStaticEquilibrium(millard_, l_mt, 0.0);
  const double cos_a = std::cos(relaxed.pennation_angle);
  const double v = v_mt * cos_a;  // the fibre takes the path's speed along the tendon (tendon speed neglected)
  const MuscleState s = FiberStateAt(millard_, relaxed.fiber_length, v, 1.0, l_mt);
  return {s.active_fiber_force * cos_a, relaxed.tendon_force};
}

MuscleState MuscleForceLaw::StaticEquilibrium(double l_mt, double a) const {
  return model_ == MuscleModel::kThelen2003 ? SolveStaticEquilibrium(thelen_, l_mt, a) : SolveStaticEquilibrium(millard_, l_mt, a);
}

}  // namespace msk
