#pragma once
/// @file
/// Unit shapes that the scene scales into place: the stand-ins for missing meshes, the
/// muscle segments, markers, the handle and the load arrow.

#include "view/scene.hpp"

namespace view {

Mesh UnitSphere(int rings = 10, int segments = 16);           ///< radius 1 about the origin
Mesh UnitCylinder(int segments = 12, bool centred = false);   ///< radius 1 along +y, y ∈ [0, 1] (centred: [−0.5, 0.5]); capped
Mesh UnitBox();                                               ///< [−1, 1]³ (half lengths 1)
/// An arrow of length 1 along +y from the origin: a shaft of radius `shaft`, a cone of radius
/// `head` over the last `head_length`.
Mesh UnitArrow(float shaft = 0.02f, float head = 0.05f, float head_length = 0.15f, int segments = 12);

}  // namespace view
