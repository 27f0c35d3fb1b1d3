#pragma once
/// @file
/// What a model shows: the geometry attached to its bodies (OpenSim 4.x `<attached_geometry>`
/// on bodies and their offset frames, 3.x `<VisibleObject>`). Kept with the model so that a
/// model written back or scaled still shows its bones; the analyses never read it.

#include <Eigen/Core>
#include <string>

#include "msk/core/frames.hpp"

namespace msk {

enum class GeometryShape { kMesh, kSphere, kCylinder, kBrick, kEllipsoid };

struct AttachedGeometry {
  std::string name;
  int body = 0;                            ///< index into Model::bodies
  Transform X_BG = Transform::Identity();  ///< the geometry's frame in the body (offset frames folded in)
  GeometryShape shape = GeometryShape::kMesh;
  std::string mesh_file;                   ///< as the model names it (kMesh)
  Eigen::Vector3d scale{1, 1, 1};          ///< scale_factors
  /// Sphere: radius; Cylinder: radius, half height (along y); Brick: half lengths; Ellipsoid: radii.
  Eigen::Vector3d dimensions{0, 0, 0};
  Eigen::Vector4d rgba{1, 1, 1, 1};        ///< Appearance color and opacity
  int source_line = 0;
};

}  // namespace msk
