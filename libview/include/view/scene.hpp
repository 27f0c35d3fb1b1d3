#pragma once
/// @file
/// An animated 3-D scene as glTF 2.0 describes one (Khronos glTF 2.0 §3.5–3.11): triangle
/// meshes with one material each, a node tree with static TRS transforms, and one animation
/// whose channels move nodes' translation, rotation or scale over a common time axis. Values a
/// glTF animation cannot carry (a muscle's activation per frame, which sets its colour) ride in
/// a material's `extras` and are applied by the viewer (viewer_page.hpp).
/// Units are metres and seconds; glTF's frame is right-handed with +y up, as OpenSim's ground.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace view {

struct Material {
  std::string name;
  Eigen::Vector4f rgba{0.9f, 0.9f, 0.9f, 1.0f};  ///< base colour, linear, alpha < 1 → blended
  float metallic = 0.0f, roughness = 0.7f;
  std::vector<float> activation;  ///< per animation frame in [0, 1] (extras.activation), or empty
};

struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions;  ///< in the node's frame
  std::vector<Eigen::Vector3f> normals;    ///< per position
  std::vector<std::uint32_t> indices;      ///< triangles (three per face)
  int material = -1;
};

struct Node {
  std::string name;
  int parent = -1;  ///< index into Scene::nodes (parents precede children), or −1 for a root
  int mesh = -1;
  Eigen::Vector3d translation{0, 0, 0};
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale{1, 1, 1};
  std::string extras_json;  ///< a JSON object written as the node's extras, or empty
};

Material MakeMaterial(std::string name, const Eigen::Vector4f& rgba, float metallic = 0.0f, float roughness = 0.7f);
Node MakeNode(std::string name, int parent, int mesh = -1);

enum class TrackPath { kTranslation, kRotation, kScale };

/// One animation channel: the node's translation/scale (3 per frame) or rotation (unit
/// quaternion x y z w, 4 per frame), at Scene::times, linearly interpolated (slerp for rotation).
struct Track {
  int node = -1;
  TrackPath path = TrackPath::kTranslation;
  std::vector<float> values;
};

struct Scene {
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<Node> nodes;
  std::vector<double> times;  ///< s, increasing, from 0; empty for a still scene
  std::vector<Track> tracks;
  std::string animation_name = "trial";
  std::string extras_json;  ///< JSON object for the scene's extras (e.g. the source files)

  int AddMaterial(Material m);
  int AddMesh(Mesh m);
  int AddNode(Node n);
  /// The track of `node` and `path`, created empty (values reserved for every frame) on first use.
  /// A reference stays valid only until the next track is created.
  Track& TrackOf(int node, TrackPath path);

 private:
  std::map<std::pair<int, int>, std::size_t> track_index_;  ///< (node, path) → index into tracks
};

}  // namespace view
