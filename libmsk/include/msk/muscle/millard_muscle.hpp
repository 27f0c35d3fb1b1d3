#pragma once
/// @file
/// The Millard 2012 equilibrium muscle-tendon unit (Millard et al. 2013; docs/requirements.md §3, thesis
/// §5.1.1): a Hill-type fibre (active force-length, force-velocity, passive force-length,
/// damping) in series with an elastic or rigid tendon, the fibre pennated at constant
/// thickness h = l_opt sin α_opt. Equilibrium: the tendon carries what the fibre pulls along it,
///   F0 [a f_L(l̃) f_V(ṽ) + f_PE(l̃) + β ṽ] cos α = F0 f_T((l_MT − l cos α)/l_Ts).

#include <string>

#include "msk/model/muscle_description.hpp"
#include "msk/muscle/millard_curves.hpp"

namespace msk {

struct MillardMuscle {
  std::string name;
  double max_isometric_force = 0;      ///< F0, N
  double optimal_fiber_length = 0;     ///< l_opt, m
  double tendon_slack_length = 0;      ///< l_Ts, m
  double pennation_angle_at_optimal = 0;  ///< α_opt, rad
  double max_contraction_velocity = 10;   ///< l_opt/s
  double fiber_damping = 0.1;             ///< β
  double max_pennation_angle = 1.4706289056333368;  ///< acos(0.1), rad
  bool rigid_tendon = false;
  SmoothCurve active_force_length, force_velocity, fiber_force_length, tendon_force_length;

  /// h = l_opt sin α_opt.
  double thickness() const;
  /// The shortest fibre: max(min active length, h / sin(max pennation)), m.
  double min_fiber_length() const;
};

/// The muscle as the model file describes it (curve parameters over OpenSim's defaults).
MillardMuscle MillardMuscleFrom(const Muscle& description);

struct MuscleState {
  double fiber_length = 0;          ///< m
  double norm_fiber_length = 0;     ///< l / l_opt
  double pennation_angle = 0;       ///< rad
  double tendon_length = 0;         ///< m
  double tendon_force = 0;          ///< N
  double active_fiber_force = 0;    ///< N, F0 a f_L f_V
  double passive_fiber_force = 0;   ///< N, F0 (f_PE + β ṽ)
  double fiber_force_along_tendon = 0;  ///< N
  double fiber_velocity = 0;        ///< m/s
  double active_force_length_multiplier = 0;
  double force_velocity_multiplier = 1;
  bool at_min_fiber_length = false;  ///< the fibre is held at its lower bound
  double residual = 0;               ///< N, tendon force − fibre force along the tendon
};

/// Static equilibrium at MTU length l_MT and activation a with the fibre at rest (what
/// OpenSim's equilibrateMuscles gives for a still pose): one unknown, the fibre length along
/// the tendon x ∈ (0, l_MT − l_Ts], with the tendon force falling and the fibre force rising as
/// x grows; bracketed and solved by a safeguarded Newton iteration to |residual| < 1e-12 F0.
/// Rigid tendon: x = l_MT − l_Ts. Throws std::invalid_argument for non-positive lengths.
MuscleState SolveStaticEquilibrium(const MillardMuscle& m, double mtu_length, double activation);

/// The fibre state at a given fibre length and velocity (rigid-tendon use, and the
/// force-length-velocity bound of static optimisation).
MuscleState FiberStateAt(const MillardMuscle& m, double fiber_length, double fiber_velocity, double activation, double mtu_length);

}  // namespace msk
