// Binary glTF writer (glb_writer.hpp). Layout: every array goes into one BIN buffer, each in
// its own 4-byte-aligned buffer view; accessors point at them. Sizes: the JSON chunk is padded
// with spaces and the BIN chunk with zeros to multiples of 4 (glTF 2.0 §4.4.3).
#include "view/glb_writer.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "msk/io/atomic_file.hpp"

namespace view {
namespace {
using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedInt = 5125;  // glTF componentType
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

class Builder {
 public:
  // A buffer view of `bytes`, padded to 4; returns its index.
  int View(const void* data, std::size_t bytes, int target) {
    const std::size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    if (bytes) std::memcpy(bin_.data() + offset, data, bytes);
    while (bin_.size() % 4) bin_.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    views_.push_back(v);
    return static_cast<int>(views_.size()) - 1;
  }
  // An accessor over `count` elements of `width` floats, with min and max per component.
  int Floats(const float* data, std::size_t count, int width, int target) {
    static const char* kType[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    std::vector<float> lo(static_cast<std::size_t>(width), std::numeric_limits<float>::infinity()),
        hi(static_cast<std::size_t>(width), -std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < count; ++i)
      for (int k = 0; k < width; ++k) {
        const float x = data[i * static_cast<std::size_t>(width) + static_cast<std::size_t>(k)];
        if (!std::isfinite(x)) throw std::invalid_argument("view::WriteGlb: a non-finite value in an accessor");
        lo[static_cast<std::size_t>(k)] = std::min(lo[static_cast<std::size_t>(k)], x);
        hi[static_cast<std::size_t>(k)] = std::max(hi[static_cast<std::size_t>(k)], x);
      }
    json a = {{"bufferView", View(data, count * static_cast<std::size_t>(width) * sizeof(float), target)},
              {"componentType", kFloat},
              {"count", count},
              {"type", kType[width]}};
    if (count) a["min"] = lo, a["max"] = hi;
    accessors_.push_back(a);
    return static_cast<int>(accessors_.size()) - 1;
  }
  int Indices(const std::vector<std::uint32_t>& idx) {
    std::uint32_t lo = std::numeric_limits<std::uint32_t>::max(), hi = 0;
    for (std::uint32_t i : idx) lo = std::min(lo, i), hi = std::max(hi, i);
    json a = {{"bufferView", View(idx.data(), idx.size() * sizeof(std::uint32_t), kElementArrayBuffer)},
              {"componentType", kUnsignedInt},
              {"count", idx.size()},
              {"type", "SCALAR"}};
    if (!idx.empty()) a["min"] = {lo}, a["max"] = {hi};
    accessors_.push_back(a);
    return static_cast<int>(accessors_.size()) - 1;
  }
  json& views() { return views_; }
  json& accessors() { return accessors_; }
  std::vector<std::uint8_t>& bin() { return bin_; }

 private:
  std::vector<std::uint8_t> bin_;
  json views_ = json::array(), accessors_ = json::array();
};

const char* PathName(TrackPath p) {
  switch (p) {
    case TrackPath::kTranslation: return "translation";
    case TrackPath::kRotation: return "rotation";
    case TrackPath::kScale: return "scale";
  }
  return "";
}

json Extras(const std::string& text, const std::string& owner) {
  if (text.empty()) return nullptr;
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("view::WriteGlb: extras of " + owner + " are not a JSON object");
  return j;
}

void Put32(std::string& s, std::uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);  // glb is little-endian, as every platform we build on
  s.append(b, 4);
}

}  // namespace

GlbSummary WriteGlb(const Scene& scene, const std::string& path) {
  Builder b;
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "msk-view (libview)"}};
  json materials = json::array();
  for (const Material& m : scene.materials) {
    json j = {{"name", m.name},
              {"pbrMetallicRoughness",
               {{"baseColorFactor", {m.rgba[0], m.rgba[1], m.rgba[2], m.rgba[3]}}, {"metallicFactor", m.metallic}, {"roughnessFactor", m.roughness}}},
              {"doubleSided", true}};
    if (m.rgba[3] < 1.0f) j["alphaMode"] = "BLEND";
    if (!m.activation.empty()) {
      if (!scene.times.empty() && m.activation.size() != scene.times.size())
        throw std::invalid_argument("view::WriteGlb: material '" + m.name + "' has " + std::to_string(m.activation.size()) + " activations for " +
                                    std::to_string(scene.times.size()) + " frames");
      json a = json::array();
      for (float x : m.activation) a.push_back(std::round(x * 1000.0f) / 1000.0f);  // 0.1 % steps: what a colour can show
      j["extras"] = {{"activation", a}};
    }
    materials.push_back(j);
  }
  json meshes = json::array();
  for (const Mesh& m : scene.meshes) {
    if (m.normals.size() != m.positions.size()) throw std::invalid_argument("view::WriteGlb: mesh '" + m.name + "' needs one normal per position");
    if (m.indices.size() % 3) throw std::invalid_argument("view::WriteGlb: mesh '" + m.name + "' index count is not a multiple of 3");
    for (std::uint32_t i : m.indices)
      if (i >= m.positions.size()) throw std::invalid_argument("view::WriteGlb: mesh '" + m.name + "' indexes past its positions");
    json prim = {{"attributes",
                  {{"POSITION", b.Floats(m.positions.empty() ? nullptr : m.positions[0].data(), m.positions.size(), 3, kArrayBuffer)},
                   {"NORMAL", b.Floats(m.normals.empty() ? nullptr : m.normals[0].data(), m.normals.size(), 3, kArrayBuffer)}}},
                 {"indices", b.Indices(m.indices)},
                 {"mode", 4}};
    if (m.material >= 0) prim["material"] = m.material;
    meshes.push_back({{"name", m.name}, {"primitives", json::array({prim})}});
  }
  json nodes = json::array(), roots = json::array();
  std::vector<json> children(scene.nodes.size(), json::array());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& n = scene.nodes[i];
    if (n.parent >= static_cast<int>(i)) throw std::invalid_argument("view::WriteGlb: node '" + n.name + "' precedes its parent");
    if (n.parent < 0) roots.push_back(i);
    else children[static_cast<std::size_t>(n.parent)].push_back(i);
  }
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& n = scene.nodes[i];
    const Eigen::Quaterniond q = n.rotation.normalized();
    json j = {{"name", n.name}, {"translation", {n.translation.x(), n.translation.y(), n.translation.z()}},
              {"rotation", {q.x(), q.y(), q.z(), q.w()}}, {"scale", {n.scale.x(), n.scale.y(), n.scale.z()}}};
    if (n.mesh >= 0) j["mesh"] = n.mesh;
    if (!children[i].empty()) j["children"] = children[i];
    if (json e = Extras(n.extras_json, "node '" + n.name + "'"); !e.is_null()) j["extras"] = e;
    nodes.push_back(j);
  }
  doc["scene"] = 0;
  doc["scenes"] = json::array({{{"nodes", roots}}});
  if (json e = Extras(scene.extras_json, "the scene"); !e.is_null()) doc["scenes"][0]["extras"] = e;
  if (!scene.tracks.empty()) {
    if (scene.times.empty()) throw std::invalid_argument("view::WriteGlb: animation tracks without times");
    std::vector<float> t(scene.times.begin(), scene.times.end());
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1])) throw std::invalid_argument("view::WriteGlb: animation times must increase (frame " + std::to_string(i) + ")");
    const int input = b.Floats(t.data(), t.size(), 1, 0);
    json samplers = json::array(), channels = json::array();
    for (const Track& tr : scene.tracks) {
      const int width = tr.path == TrackPath::kRotation ? 4 : 3;
      if (tr.node < 0 || tr.node >= static_cast<int>(scene.nodes.size())) throw std::invalid_argument("view::WriteGlb: a track names no node");
      if (tr.values.size() != t.size() * static_cast<std::size_t>(width))
        throw std::invalid_argument("view::WriteGlb: track " + std::string(PathName(tr.path)) + " of node '" + scene.nodes[static_cast<std::size_t>(tr.node)].name +
                                    "' has " + std::to_string(tr.values.size()) + " values for " + std::to_string(t.size()) + " frames");
      samplers.push_back({{"input", input}, {"output", b.Floats(tr.values.data(), t.size(), width, 0)}, {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", tr.node}, {"path", PathName(tr.path)}}}});
    }
    doc["animations"] = json::array({{{"name", scene.animation_name}, {"samplers", samplers}, {"channels", channels}}});
  }
  if (!materials.empty()) doc["materials"] = materials;
  if (!meshes.empty()) doc["meshes"] = meshes;
  doc["nodes"] = nodes;
  doc["accessors"] = b.accessors();
  doc["bufferViews"] = b.views();
  doc["buffers"] = json::array({{{"byteLength", b.bin().size()}}});

  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  std::string out;
  const std::size_t total = 12 + 8 + text.size() + 8 + b.bin().size();
  if (total > std::numeric_limits<std::uint32_t>::max()) throw std::invalid_argument("view::WriteGlb: the scene exceeds glb's 4 GiB limit");
  Put32(out, 0x46546C67u);  // "glTF"
  Put32(out, 2);
  Put32(out, static_cast<std::uint32_t>(total));
  Put32(out, static_cast<std::uint32_t>(text.size()));
  Put32(out, 0x4E4F534Au);  // "JSON"
  out += text;
  Put32(out, static_cast<std::uint32_t>(b.bin().size()));
  Put32(out, 0x004E4942u);  // "BIN\0"
  out.append(reinterpret_cast<const char*>(b.bin().data()), b.bin().size());
  msk::WriteFileAtomically(path, [&](std::ostream& os) { os.write(out.data(), static_cast<std::streamsize>(out.size())); });
  GlbSummary s;
  s.bytes = out.size();
  s.json_bytes = text.size();
  s.accessors = static_cast<int>(b.accessors().size());
  return s;
}

}  // namespace view
