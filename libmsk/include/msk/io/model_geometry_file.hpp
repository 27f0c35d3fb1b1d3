#pragma once
/// @file
/// Where a model's mesh files are found. The geometry itself (model/attached_geometry.hpp:
/// 4.x `<attached_geometry>` on bodies, ground and offset frames, 3.x `<VisibleObject>`) is read
/// by ReadOsim into Model::geometry (io/model_geometry_file.cpp); a failure there is a warning,
/// as looks never stop an analysis.

#include <string>
#include <vector>


namespace msk {

/// Where OpenSim looks for a `<mesh_file>`: the model's folder, its Geometry/ and geometry/
/// subfolders, then `search_dirs` in order. Returns the first existing path, or "" if none.
std::string FindMeshFile(const std::string& mesh_file, const std::string& osim_path, const std::vector<std::string>& search_dirs);

}  // namespace msk
