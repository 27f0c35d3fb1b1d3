#pragma once
/// @file
/// The four curves of the Millard 2012 equilibrium muscle (Millard et al. 2013, J Biomech Eng
/// 135(2) 021005), built from the same shape parameters OpenSim's ActiveForceLengthCurve,
/// ForceVelocityCurve, FiberForceLengthCurve and TendonForceLengthCurve take, with OpenSim 4's
/// defaults. Normalised units: fibre length by optimal fibre length, velocity by the maximum
/// contraction velocity, tendon length by slack length, force by maximum isometric force.

#include "msk/model/muscle_properties.hpp"
#include "msk/muscle/smooth_curve.hpp"

namespace msk {

struct ActiveForceLengthParameters {
  double min_norm_active_fiber_length = 0.47 - 0.0259;
  double transition_norm_fiber_length = 0.73;
  double max_norm_active_fiber_length = 1.8123;
  double shallow_ascending_slope = 0.8616;
  double minimum_value = 0.1;
};

struct ForceVelocityParameters {
  double concentric_slope_at_vmax = 0;
  double concentric_slope_near_vmax = 0.25;
  double isometric_slope = 5;
  double eccentric_slope_at_vmax = 0;
  double eccentric_slope_near_vmax = 0.15;
  double max_eccentric_velocity_force_multiplier = 1.4;
  double concentric_curviness = 0.6;
  double eccentric_curviness = 0.9;
};

struct FiberForceLengthParameters {
  double strain_at_zero_force = 0;
  double strain_at_one_norm_force = 0.7;
  double stiffness_at_low_force = 0.2;
  double stiffness_at_one_norm_force = 2.0 / 0.7;
  double curviness = 0.75;
};

struct TendonForceLengthParameters {
  double strain_at_one_norm_force = 0.049;
  double stiffness_at_one_norm_force = 1.375 / 0.049;
  double norm_force_at_toe_end = 2.0 / 3.0;
  double curviness = 0.5;
};

/// Five corners: the steep ascending limb, the shallow ascending plateau, the top at
/// l̃ = 1, and the descending limb, meeting at points set from the parameters (the plateau's
/// shoulder 5 % of optimal length either side of 1).
SmoothCurve ActiveForceLengthCurve(const ActiveForceLengthParameters& p);
/// Four corners through (−1, 0), (−0.9, ·), (0, 1), (0.9, ·), (1, f_max,ecc).
SmoothCurve ForceVelocityCurve(const ForceVelocityParameters& p);
/// The inverse of the force–velocity curve (needs non-zero slopes at ±vmax).
SmoothCurve ForceVelocityInverseCurve(const ForceVelocityParameters& p);
/// Two corners: a low-stiffness toe from zero force, then up to 1 at strain_at_one_norm_force.
SmoothCurve FiberForceLengthCurve(const FiberForceLengthParameters& p);
/// Two corners: the toe, then the linear region from norm_force_at_toe_end on.
SmoothCurve TendonForceLengthCurve(const TendonForceLengthParameters& p);

/// A curve's parameters from what the model file sets of its element (Muscle::millard_curves),
/// over OpenSim's defaults; the fibre and tendon curves' optional stiffnesses and curviness,
/// left empty, derived from the strains as OpenSim derives them. Throws std::invalid_argument
/// where only some of those optional properties are set (OpenSim refuses the mixture).
ActiveForceLengthParameters ActiveForceLengthFrom(const PropertySet<ActiveForceLengthProperty>& values);
ForceVelocityParameters ForceVelocityFrom(const PropertySet<ForceVelocityProperty>& values);
FiberForceLengthParameters FiberForceLengthFrom(const PropertySet<FiberForceLengthProperty>& values);
TendonForceLengthParameters TendonForceLengthFrom(const PropertySet<TendonForceLengthProperty>& values);

}  // namespace msk
