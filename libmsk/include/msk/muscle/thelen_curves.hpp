#pragma once
/// @file
/// The Thelen 2003 muscle-tendon curves (Thelen 2003, J Biomech Eng 125(1) 70–77, eq 1–6), used
/// by OpenSim's arm26 (Thelen2003Muscle), in normalised units:
///   active force-length   f_L = exp(−(l̃ − 1)²/γ)                          (γ = KshapeActive)
///   passive force-length  f_PE = (exp(k_PE (l̃ − 1)/ε0M) − 1)/(exp(k_PE) − 1) for l̃ > 1, else 0  (k_PE = KshapePassive, ε0M = FmaxMuscleStrain)
///   tendon                f_T = F_toe/(e^{k_toe} − 1)(e^{k_toe ε/ε_toe} − 1) for ε ≤ ε_toe,
///                         k_lin (ε − ε_toe) + F_toe beyond, ε_toe = 0.609 ε0T, k_lin = 1.712/ε0T,
///                         F_toe = 0.33, k_toe = 3                          (ε0T = FmaxTendonStrain)
///   force-velocity (full activation, l̃ = 1, ṽ = v/v_max), from eq 6 solved for the force:
///     shortening  f_V = (1 + ṽ)/(1 − ṽ/A_f),   lengthening  f_V = (1 + c ṽ F_len)/(1 + c ṽ),
///     c = (2 + 2/A_f)/(F_len − 1).

#include "msk/model/muscle_description.hpp"

namespace msk {

struct ThelenParameters {
  double max_isometric_force = 0, optimal_fiber_length = 0, tendon_slack_length = 0, pennation_angle_at_optimal = 0;
  double max_contraction_velocity = 10;
  double tendon_strain = 0.04;   ///< FmaxTendonStrain
  double muscle_strain = 0.6;    ///< FmaxMuscleStrain
  double shape_active = 0.45;    ///< KshapeActive
  double shape_passive = 5.0;    ///< KshapePassive
  double af = 0.25;              ///< Af
  double flen = 1.4;             ///< Flen
};

/// From a Thelen2003Muscle description (properties over OpenSim's defaults).
ThelenParameters ThelenParametersFrom(const Muscle& m);

double ThelenActiveForceLength(const ThelenParameters& p, double norm_fiber_length);
double ThelenPassiveForceLength(const ThelenParameters& p, double norm_fiber_length);
double ThelenTendonForce(const ThelenParameters& p, double tendon_strain);
double ThelenForceVelocity(const ThelenParameters& p, double norm_fiber_velocity);

}  // namespace msk
