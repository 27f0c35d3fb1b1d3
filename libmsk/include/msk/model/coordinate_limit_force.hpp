#pragma once
/// @file
/// OpenSim's CoordinateLimitForce: a spring-damper on one coordinate that engages beyond its
/// limits. For a rotational coordinate the file's limits, transition, stiffness and damping
/// are per degree (w = π/180), for any other (translational, *coupled*) the values are taken
/// as SI (w = 1). With K_up(q) = step(0 → K_u, q_u, q_u + w·transition) and
/// K_low(q) = step(K_l → 0, q_l − w·transition, q_l), step the quintic 10s³ − 15s⁴ + 6s⁵,
///   f = −K_up (q − q_u) + K_low (q_l − q) − d (K_up/K_u + K_low/K_l) q̇,
/// K_u = upper_stiffness/w, q_u = w·upper_limit, d = damping/w (similarly lower).

#include <string>
#include <vector>

namespace msk {

/// Read from the file by io/osim_file.cpp, in SI (the per-degree values converted there).
struct CoordinateLimitForce {
  std::string name;
  int coordinate = -1;
  double q_upper = 0, q_lower = 0, k_upper = 0, k_lower = 0, damping = 0, transition = 0;  ///< SI
  bool applies_force = true;                                                               ///< OpenSim's appliesForce
  int source_line = 0;

  /// Generalized force on the coordinate at (q, q̇) of that coordinate.
  double Force(double q, double qdot) const;
};

}  // namespace msk
