#pragma once
/// @file
/// What an OpenSim model shows (model/attached_geometry.hpp), read from the file: 4.x
/// `<attached_geometry>` (Mesh, Sphere, Cylinder, Brick, Ellipsoid) on bodies, ground and
/// offset frames; 3.x `<VisibleObject>` display geometry. And where a mesh file is found.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/core/frames.hpp"
#include "msk/model/attached_geometry.hpp"
#include "msk/model/model.hpp"

namespace msk {

/// The visible geometry of the model in `osim_path`, resolved against `model` (read from the
/// same file: bodies by name). Geometry whose Appearance is not visible is left out. Throws
/// ParseError naming the file and line for a socket that names no body or frame. ReadOsim
/// fills Model::geometry with it (a failure there is a warning: looks never stop an analysis).
std::vector<AttachedGeometry> ReadModelGeometry(const std::string& osim_path, const Model& model);

/// Where OpenSim looks for a `<mesh_file>`: the model's folder, its Geometry/ and geometry/
/// subfolders, then `search_dirs` in order. Returns the first existing path, or "" if none.
std::string FindMeshFile(const std::string& mesh_file, const std::string& osim_path, const std::vector<std::string>& search_dirs);

}  // namespace msk
