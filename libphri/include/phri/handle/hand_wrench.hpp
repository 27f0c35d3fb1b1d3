#pragma once
/// @file
/// The wrench the person's hand applies to the handle, from the force-torque reading and the
/// handle's motion, and the reverse (what the sensor reads for a given hand wrench, which the
/// trial simulator needs).
///
/// Newton–Euler for the handle (mass m, mass centre C, inertia I_C, all moving with S) under
/// the hand's wrench (f_h at the grip point G, τ_h), the sensor's reaction (−f_S, −τ_S at S)
/// and gravity g, in W axes:
///   m a_C          = f_h − f_S + m g
///   I_C α + ω×I_C ω = τ_h + (G − C)×f_h − τ_S − (S − C)×f_S
/// so the hand's load is the sensor reading plus the handle's inertial load minus its weight:
///   f_h = f_S + m (a_C − g),
///   τ_h = τ_S + (S − C)×f_S − (G − C)×f_h + I_C α + ω×I_C ω.

#include <Eigen/Core>

#include "phri/handle/handle.hpp"
#include "phri/robot/endpoint_motion.hpp"

namespace phri {

/// Pose and motion of the sensor frame S, in W.
struct HandleState {
  Transform X_WS = Transform::Identity();
  FrameMotion motion;  ///< of S (origin of S for v and a)
};

/// The sensor frame's pose and motion from the endpoint's: X_WS = X_WE · X_ES.
HandleState CalcHandleState(const HandleDescription& handle, const Transform& X_WE, const FrameMotion& endpoint);

/// A reading (f_S, τ_S), in S, as a wrench in W about the sensor origin.
Wrench SensorWrenchInWorld(const HandleState& state, const Vector6d& reading_S);

/// The wrench the hand applies to the handle, moment about the grip point, in W.
Wrench HandWrenchFromSensor(const HandleDescription& handle, const HandleState& state, const Vector6d& reading_S,
                            const Eigen::Vector3d& gravity_W);

/// The sensor reading (f_S, τ_S in S) for a hand wrench `hand` (any moment point) on the
/// moving handle: the inverse of HandWrenchFromSensor.
Vector6d SensorReadingFromHandWrench(const HandleDescription& handle, const HandleState& state, const Wrench& hand,
                                     const Eigen::Vector3d& gravity_W);

/// The load the hand receives from the handle (the negative of the wrench it applies), moment
/// about the grip point: the external load on the arm's hand in inverse dynamics (docs/requirements.md §8).
Wrench LoadOnHand(const Wrench& hand_on_handle);

}  // namespace phri
