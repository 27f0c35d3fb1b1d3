#include "view/mesh_files.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>

#include "msk/core/error.hpp"
#include "msk/io/vtp_file.hpp"

namespace view {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<FileMesh> FromVtp(const std::string& path) {
  const msk::TriangleMesh t = msk::ReadVtpFile(path);
  FileMesh f;
  f.mesh.name = std::filesystem::path(path).filename().string();
  f.mesh.positions = t.positions;
  f.mesh.normals = t.normals;
  f.mesh.indices.reserve(t.triangles.size() * 3);
  for (const auto& tri : t.triangles) f.mesh.indices.insert(f.mesh.indices.end(), tri.begin(), tri.end());
  return {std::move(f)};
}

}  // namespace

std::vector<FileMesh> ReadMeshFile(const std::string& path) {
  if (Lower(std::filesystem::path(path).extension().string()) == ".vtp") return FromVtp(path);
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_TEXTURES | aiComponent_CAMERAS | aiComponent_LIGHTS | aiComponent_ANIMATIONS);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                                                     aiProcess_PreTransformVertices | aiProcess_RemoveComponent | aiProcess_SortByPType);
  if (!scene) throw msk::ParseError(path, std::string("cannot read the mesh: ") + importer.GetErrorString());
  std::vector<FileMesh> out;
  for (unsigned int i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines: not surfaces
    FileMesh f;
    f.mesh.name = m->mName.length ? m->mName.C_Str() : std::filesystem::path(path).filename().string();
    for (unsigned int v = 0; v < m->mNumVertices; ++v) {
      f.mesh.positions.emplace_back(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z);
      const Eigen::Vector3f n = m->mNormals ? Eigen::Vector3f(m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z) : Eigen::Vector3f::UnitY();
      f.mesh.normals.push_back(n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitY());
    }
    for (unsigned int k = 0; k < m->mNumFaces; ++k)
      if (m->mFaces[k].mNumIndices == 3) f.mesh.indices.insert(f.mesh.indices.end(), m->mFaces[k].mIndices, m->mFaces[k].mIndices + 3);
    if (m->mMaterialIndex < scene->mNumMaterials) {
      aiColor4D c;
      if (scene->mMaterials[m->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
        f.rgba = {c.r, c.g, c.b, 1.0f};
        f.has_colour = true;
      }
    }
    out.push_back(std::move(f));
  }
  if (out.empty()) throw msk::ParseError(path, "the mesh file holds no triangles");
  return out;
}

}  // namespace view
