#pragma once
/// @file
/// Meshes from files: OpenSim's .vtp (msk::ReadVtpFile) and what assimp reads (COLLADA .dae,
/// .stl, .obj, .ply, … — the formats URDFs name), each as triangle meshes in the file's own
/// frame with their colours.

#include <string>
#include <vector>

#include "view/scene.hpp"

namespace view {

struct FileMesh {
  Mesh mesh;                       ///< positions in the file's frame, material unset
  Eigen::Vector4f rgba{1, 1, 1, 1};
  bool has_colour = false;         ///< the file gave a diffuse colour
};

/// Reads every mesh in the file, with the file's node transforms applied. COLLADA's up axis
/// is ignored, as URDF means: a link's mesh is in the link's frame whatever the file declares.
/// Throws msk::ParseError naming the file and assimp's or the VTP reader's message.
std::vector<FileMesh> ReadMeshFile(const std::string& path);

}  // namespace view
