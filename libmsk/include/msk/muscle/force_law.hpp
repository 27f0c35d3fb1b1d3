#pragma once
/// @file
/// Muscle force as static optimisation uses it (SPEC §6): the force a muscle puts along its
/// path is affine in its activation, F(a) = a·F_active + F_passive, with
/// - the ideal force generator: F_active = F0, F_passive = 0;
/// - the force-length-velocity bound (OpenSim's StaticOptimization with muscle physiology):
///   the fibre follows the path with a rigid tendon, l cos α = l_MT − l_Ts, l̇ cos α = v_MT, and
///   F_active = F0 f_L(l̃) f_V(ṽ) cos α, F_passive = F0 f_PE(l̃) cos α.

#include "msk/muscle/millard_muscle.hpp"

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

}  // namespace msk
