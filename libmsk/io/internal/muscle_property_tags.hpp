#pragma once
// OpenSim's tags for the typed muscle properties (model/muscle_properties.hpp), in enum order:
// the one place the reader takes them out of the element and the writer puts them back.

#include <iterator>
#include <map>
#include <string>

#include "msk/model/muscle_description.hpp"

namespace msk::internal {

inline constexpr const char* kMusclePropertyTags[] = {"min_control",      "max_control",      "fiber_damping", "maximum_pennation_angle",
                                                       "FmaxTendonStrain", "FmaxMuscleStrain", "KshapeActive",  "KshapePassive",
                                                       "Af",               "Flen"};
inline constexpr const char* kActiveForceLengthTags[] = {"min_norm_active_fiber_length", "transition_norm_fiber_length",
                                                         "max_norm_active_fiber_length", "shallow_ascending_slope", "minimum_value"};
inline constexpr const char* kForceVelocityTags[] = {"concentric_slope_at_vmax",  "concentric_slope_near_vmax",
                                                     "isometric_slope",           "eccentric_slope_at_vmax",
                                                     "eccentric_slope_near_vmax", "max_eccentric_velocity_force_multiplier",
                                                     "concentric_curviness",      "eccentric_curviness"};
inline constexpr const char* kFiberForceLengthTags[] = {"strain_at_zero_force", "strain_at_one_norm_force", "stiffness_at_low_force",
                                                        "stiffness_at_one_norm_force", "curviness"};
inline constexpr const char* kTendonForceLengthTags[] = {"strain_at_one_norm_force", "stiffness_at_one_norm_force", "norm_force_at_toe_end",
                                                         "curviness"};

/// The tags of K's properties (as many as K::kCount).
template <class K>
const char* const* PropertyTags();
template <>
inline const char* const* PropertyTags<MuscleProperty>() { return kMusclePropertyTags; }
template <>
inline const char* const* PropertyTags<ActiveForceLengthProperty>() { return kActiveForceLengthTags; }
template <>
inline const char* const* PropertyTags<ForceVelocityProperty>() { return kForceVelocityTags; }
template <>
inline const char* const* PropertyTags<FiberForceLengthProperty>() { return kFiberForceLengthTags; }
template <>
inline const char* const* PropertyTags<TendonForceLengthProperty>() { return kTendonForceLengthTags; }

static_assert(std::size(kMusclePropertyTags) == PropertySet<MuscleProperty>::kSize);
static_assert(std::size(kActiveForceLengthTags) == PropertySet<ActiveForceLengthProperty>::kSize);
static_assert(std::size(kForceVelocityTags) == PropertySet<ForceVelocityProperty>::kSize);
static_assert(std::size(kFiberForceLengthTags) == PropertySet<FiberForceLengthProperty>::kSize);
static_assert(std::size(kTendonForceLengthTags) == PropertySet<TendonForceLengthProperty>::kSize);

/// Calls visit(tag, set) for each Millard curve element: its tag and its set in `curves`
/// (MillardCurveProperties, const or not).
template <class Curves, class Visit>
void ForEachMillardCurve(Curves& curves, Visit&& visit) {
  visit("ActiveForceLengthCurve", curves.active_force_length);
  visit("ForceVelocityCurve", curves.force_velocity);
  visit("FiberForceLengthCurve", curves.fiber_force_length);
  visit("TendonForceLengthCurve", curves.tendon_force_length);
}

/// Whether `tag` is one of the Millard curve elements.
inline bool IsMillardCurve(const std::string& tag) {
  bool found = false;
  const MillardCurveProperties none;
  ForEachMillardCurve(none, [&](const char* t, const auto&) { found = found || tag == t; });
  return found;
}

/// Moves K's properties out of a bag read by tag into `set` (the bag keeps the rest).
template <class K>
void TakeProperties(std::map<std::string, double>& bag, PropertySet<K>& set) {
  const char* const* tags = PropertyTags<K>();
  for (std::size_t k = 0; k < PropertySet<K>::kSize; ++k) {
    const auto it = bag.find(tags[k]);
    if (it == bag.end()) continue;
    set.values[k] = it->second;
    bag.erase(it);
  }
}

/// Moves the curve element `tag`'s properties out of the muscle's curve bags into `set`, marking
/// it present when the file has the element; an element left with nothing else is dropped.
template <class K>
void TakeCurve(Muscle& mu, const char* tag, PropertySet<K>& set) {
  const auto it = mu.curves.find(tag);
  if (it == mu.curves.end()) return;
  set.present = true;
  TakeProperties(it->second, set);
  if (it->second.empty()) mu.curves.erase(it);
}

/// Calls write(tag, value) for each set property of `set`, in enum order.
template <class K, class Write>
void ForEachSetProperty(const PropertySet<K>& set, Write&& write) {
  const char* const* tags = PropertyTags<K>();
  for (std::size_t k = 0; k < PropertySet<K>::kSize; ++k)
    if (set.values[k]) write(tags[k], *set.values[k]);
}

}  // namespace msk::internal
