#include "view/scene.hpp"

#include <stdexcept>

namespace view {

Material MakeMaterial(std::string name, const Eigen::Vector4f& rgba, float metallic, float roughness) {
  Material m;
  m.name = std::move(name);
  m.rgba = rgba;
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

Node MakeNode(std::string name, int parent, int mesh) {
  Node n;
  n.name = std::move(name);
  n.parent = parent;
  n.mesh = mesh;
  return n;
}

int Scene::AddMaterial(Material m) {
  materials.push_back(std::move(m));
  return static_cast<int>(materials.size()) - 1;
}

int Scene::AddMesh(Mesh m) {
  meshes.push_back(std::move(m));
  return static_cast<int>(meshes.size()) - 1;
}

int Scene::AddNode(Node n) {
  if (n.parent >= static_cast<int>(nodes.size())) throw std::invalid_argument("view::Scene: node '" + n.name + "' added before its parent");
  nodes.push_back(std::move(n));
  return static_cast<int>(nodes.size()) - 1;
}

Track& Scene::TrackOf(int node, TrackPath path) {
  const auto key = std::make_pair(node, static_cast<int>(path));
  if (const auto it = track_index_.find(key); it != track_index_.end() && it->second < tracks.size() && tracks[it->second].node == node &&
                                              tracks[it->second].path == path)
    return tracks[it->second];
  for (std::size_t i = 0; i < tracks.size(); ++i)  // tracks added or reordered by hand
    if (tracks[i].node == node && tracks[i].path == path) return tracks[track_index_[key] = i];
  track_index_[key] = tracks.size();
  Track t;
  t.node = node;
  t.path = path;
  t.values.reserve(times.size() * (path == TrackPath::kRotation ? 4 : 3));
  tracks.push_back(std::move(t));
  return tracks.back();
}

}  // namespace view
