#pragma once
/// @file
/// Muscle force as static optimisation uses it (docs/requirements.md §6): the force a muscle puts along its
/// path is affine in its activation, F(a) = a·F_active + F_passive, with
/// - the ideal force generator: F_active = F0, F_passive = 0;
/// - the force-length-velocity bound (OpenSim's StaticOptimization with muscle physiology):
///   the fibre follows the path with a rigid tendon, l cos α = l_MT − l_Ts, l̇ cos α = v_MT, and
///   F_active = F0 f_L(l̃) f_V(ṽ) cos α, F_passive = F0 f_PE(l̃) cos α.

#include "msk/muscle/millard_muscle.hpp"
#include "msk/muscle/thelen_muscle.hpp"

namespace msk {

struct MuscleForceCoefficients {
  double active = 0;   ///< N per unit activation, along the path
  double passive = 0;  ///< N, along the path, independent of activation
  double Force(double activation) const { return activation * active + passive; }
};

MuscleForceCoefficients IdealForce(const MillardMuscle& m);

/// At MTU length l_MT (m) and lengthening speed v_MT (m/s); the fibre is held at its minimum
/// length if the path is shorter than that.
MuscleForceCoefficients ForceLengthVelocityForce(const MillardMuscle& m, double mtu_length, double mtu_speed);

/// The same bound for a Thelen 2003 muscle (its curves, the same rigid-tendon kinematics).
MuscleForceCoefficients ForceLengthVelocityForce(const ThelenParameters& p, double mtu_length, double mtu_speed);

/// One muscle of a model, whichever its type, reduced to what static optimisation asks of it.
class MuscleForceLaw {
 public:
  explicit MuscleForceLaw(const Muscle& description);
  const std::string& name() const { return name_; }
  double max_isometric_force() const { return max_isometric_force_; }
  MuscleForceCoefficients Ideal() const { return {max_isometric_force_, 0.0}; }
  MuscleForceCoefficients ForceLengthVelocity(double mtu_length, double mtu_speed) const;
  /// The same with the tendon's compliance kept for the passive part (Millard, elastic tendon):
  /// the fibre sits where the relaxed muscle's tendon and passive fibre balance (static
  /// equilibrium at a = 0), the passive force is that tendon force, and the active part is
  /// F0 f_L f_V cos α at that fibre length. A rigid tendon would put all of the stretch beyond
  /// the slack length into the fibre and overstate the passive force many times at long
  /// lengths. Thelen muscles and rigid tendons: as ForceLengthVelocity.
  MuscleForceCoefficients ForceLengthVelocityElastic(double mtu_length, double mtu_speed) const;
  /// The optimal force OpenSim 4.6's StaticOptimization gives the muscle with muscle physiology
  /// (Muscle::calcInextensibleTendonActiveFiberForce at activation 1): the rigid-tendon bound,
  /// except that for a Millard2012EquilibriumMuscle it is the fibre's force F0 f_L f_V, not
  /// projected onto the tendon (no cos α) — measured: it reproduces OpenSim's MoBL-ARMS optimal
  /// forces, which exceed F0 f_L f_V cos α by 1/cos α (PECM1 6–8 %), docs/static_optimization.md.
  MuscleForceCoefficients OpenSimOptimalForce(double mtu_length, double mtu_speed) const;
  /// Static equilibrium of the fibre and tendon at MTU length l_MT and activation a (the fibre
  /// at rest), whichever the muscle model.
  MuscleState StaticEquilibrium(double mtu_length, double activation) const;

 private:
  std::string name_;
  MuscleModel model_;
  double max_isometric_force_ = 0;
  MillardMuscle millard_;
  ThelenParameters thelen_;
};

}  // namespace msk
