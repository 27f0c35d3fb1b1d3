#pragma once
/// @file
/// The muscle properties the force laws and static optimisation use beyond the five every muscle
/// has, typed: each is unset where the file leaves it out, and the user of the value supplies
/// OpenSim's default or the value OpenSim derives (muscle/millard_curves.cpp). Only io/ knows
/// OpenSim's tag for each (io/internal/muscle_property_tags.hpp), reading and writing them.

#include <array>
#include <cstddef>
#include <optional>

namespace msk {

/// On the muscle element.
enum class MuscleProperty {
  kMinControl,             ///< lower bound of the control (activation) in optimisation
  kMaxControl,             ///< its upper bound
  kFiberDamping,           ///< Millard: fibre damping (normalised)
  kMaxPennationAngle,      ///< Millard: maximum pennation angle (rad)
  kTendonStrainAtMaxForce, ///< Thelen: tendon strain at the maximum isometric force
  kMuscleStrainAtMaxForce, ///< Thelen: passive fibre strain at the maximum isometric force
  kActiveShape,            ///< Thelen: shape factor of the active force-length Gaussian
  kPassiveShape,           ///< Thelen: exponential shape factor of the passive force-length
  kForceVelocityShape,     ///< Thelen: force-velocity shape factor (Af)
  kLengtheningForce,       ///< Thelen: maximum normalised lengthening force (Flen)
  kCount
};

/// On the Millard muscle's active force-length curve element.
enum class ActiveForceLengthProperty {
  kMinNormActiveFiberLength,
  kTransitionNormFiberLength,
  kMaxNormActiveFiberLength,
  kShallowAscendingSlope,
  kMinimumValue,
  kCount
};

/// On its force-velocity curve element.
enum class ForceVelocityProperty {
  kConcentricSlopeAtVmax,
  kConcentricSlopeNearVmax,
  kIsometricSlope,
  kEccentricSlopeAtVmax,
  kEccentricSlopeNearVmax,
  kMaxEccentricVelocityForceMultiplier,
  kConcentricCurviness,
  kEccentricCurviness,
  kCount
};

/// On its passive fibre force-length curve element.
enum class FiberForceLengthProperty { kStrainAtZeroForce, kStrainAtOneNormForce, kStiffnessAtLowForce, kStiffnessAtOneNormForce, kCurviness, kCount };

/// On its tendon force-length curve element.
enum class TendonForceLengthProperty { kStrainAtOneNormForce, kStiffnessAtOneNormForce, kNormForceAtToeEnd, kCurviness, kCount };

/// One element's properties, by the enum K: each set or not. `present` records that the file
/// has the element (a curve element with nothing set is written back as such).
template <class K>
struct PropertySet {
  static constexpr std::size_t kSize = static_cast<std::size_t>(K::kCount);
  std::array<std::optional<double>, kSize> values{};
  bool present = false;

  const std::optional<double>& operator[](K k) const { return values[static_cast<std::size_t>(k)]; }
  std::optional<double>& operator[](K k) { return values[static_cast<std::size_t>(k)]; }
  bool has(K k) const { return (*this)[k].has_value(); }
  /// The value, or `fallback` where the file leaves it out.
  double get(K k, double fallback) const { return (*this)[k].value_or(fallback); }
  bool operator==(const PropertySet& o) const { return values == o.values && present == o.present; }
  bool operator!=(const PropertySet& o) const { return !(*this == o); }
};

/// The Millard 2012 muscle's four curve elements.
struct MillardCurveProperties {
  PropertySet<ActiveForceLengthProperty> active_force_length;
  PropertySet<ForceVelocityProperty> force_velocity;
  PropertySet<FiberForceLengthProperty> fiber_force_length;
  PropertySet<TendonForceLengthProperty> tendon_force_length;
  bool operator==(const MillardCurveProperties& o) const {
    return active_force_length == o.active_force_length && force_velocity == o.force_velocity && fiber_force_length == o.fiber_force_length &&
           tendon_force_length == o.tendon_force_length;
  }
};

}  // namespace msk
