// Attached geometry of an OpenSim model (model_geometry_file.hpp). 4.x: each Body, Ground and
// PhysicalOffsetFrame (in a body's <components> or a joint's <frames>) may hold
// <attached_geometry>; a geometry's <socket_frame> ".." is the frame holding it. 3.x: a body's
// <VisibleObject> lists <DisplayGeometry> with a 6-number <transform> (x-y-z body-fixed
// angles, then the translation) or bare <geometry_files>, scaled by the VisibleObject's
// <scale_factors>.
#include "msk/io/model_geometry_file.hpp"

#include <tinyxml2.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <map>

#include "io/internal/osim_xml.hpp"
#include "msk/core/error.hpp"

namespace msk {
namespace {
using tinyxml2::XMLElement;
namespace fs = std::filesystem;

struct BodyFrame {
  int body = 0;
  Transform X_BF = Transform::Identity();
};

class GeometryReader {
 public:
  GeometryReader(const std::string& file, const Model& model) : x_(file), model_(model) {}

  std::vector<AttachedGeometry> Read(const XMLElement* m) {
    // Offset frames first, so that a geometry's socket may name any of them.
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (Is(c, "Ground")) CollectFrames(c, 0);
      if (Is(c, "BodySet"))
        for (const XMLElement* b = Objects(c); b; b = b->NextSiblingElement()) CollectFrames(b, BodyIndex(b));
      if (Is(c, "JointSet"))
        for (const XMLElement* j = Objects(c); j; j = j->NextSiblingElement())
          if (const XMLElement* frames = j->FirstChildElement("frames"))
            for (const XMLElement* f = frames->FirstChildElement("PhysicalOffsetFrame"); f; f = f->NextSiblingElement("PhysicalOffsetFrame"))
              AddFrame(f, -1);
    }
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (Is(c, "Ground")) ReadOwner(c, BodyFrame{});
      if (Is(c, "BodySet"))
        for (const XMLElement* b = Objects(c); b; b = b->NextSiblingElement()) {
          const int index = BodyIndex(b);
          if (index < 0) continue;  // 3.x ground or a body the model reader refused
          BodyFrame body;
          body.body = index;
          ReadOwner(b, body);
          ReadVisibleObject(b, body);
        }
      if (Is(c, "JointSet"))
        for (const XMLElement* j = Objects(c); j; j = j->NextSiblingElement())
          if (const XMLElement* frames = j->FirstChildElement("frames"))
            for (const XMLElement* f = frames->FirstChildElement("PhysicalOffsetFrame"); f; f = f->NextSiblingElement("PhysicalOffsetFrame"))
              ReadOwner(f, Frame(f));
    }
    return std::move(out_);
  }

 private:
  static bool Is(const XMLElement* e, const char* tag) { return std::strcmp(e->Name(), tag) == 0; }
  static const XMLElement* Objects(const XMLElement* set) {
    const XMLElement* o = set->FirstChildElement("objects");
    return o ? o->FirstChildElement() : nullptr;
  }
  static std::string Name(const XMLElement* e) { return e->Attribute("name") ? e->Attribute("name") : ""; }

  int BodyIndex(const XMLElement* b) const {
    const std::string name = Name(b);
    if (name == "ground") return 0;
    return model_.FindBody(name);
  }

  void CollectFrames(const XMLElement* owner, int body) {
    if (const XMLElement* comps = owner->FirstChildElement("components"))
      for (const XMLElement* f = comps->FirstChildElement("PhysicalOffsetFrame"); f; f = f->NextSiblingElement("PhysicalOffsetFrame")) AddFrame(f, body);
  }

  // An offset frame on `owner_body` (socket_parent ".."), or on the body or frame its socket
  // names (owner_body −1: a joint's frame, whose parent is always named).
  void AddFrame(const XMLElement* f, int owner_body) {
    pending_[Name(f)] = {f, owner_body};
  }

  BodyFrame Frame(const XMLElement* f) {
    const std::string name = Name(f);
    if (auto it = resolved_.find(name); it != resolved_.end()) return it->second;
    const auto& [element, owner] = pending_.at(name);
    const std::string parent = x_.TextOf(element, "socket_parent", "..");
    BodyFrame base;
    if (parent == ".." && owner >= 0) base.body = owner;
    else base = Resolve(element, parent);
    BodyFrame r;
    r.body = base.body;
    r.X_BF = base.X_BF * internal::FromXyzBodyRotation(x_.Vec3Of(element, "orientation", Eigen::Vector3d::Zero()),
                                                       x_.Vec3Of(element, "translation", Eigen::Vector3d::Zero()));
    resolved_[name] = r;
    return r;
  }

  // A socket path to a body or an offset frame ("/bodyset/r_humerus", "r_humerus_offset").
  BodyFrame Resolve(const XMLElement* where, const std::string& path) {
    const std::string name = internal::LastPathComponent(path);
    if (name == "ground") return BodyFrame{};
    if (const int b = model_.FindBody(name); b >= 0) {
      BodyFrame r;
      r.body = b;
      return r;
    }
    if (pending_.count(name)) {
      if (++depth_ > 32) x_.Fail(where, "offset frames nest more than 32 deep (a cycle?) at '" + path + "'");
      BodyFrame r = Frame(pending_.at(name).first);
      --depth_;
      return r;
    }
    x_.Fail(where, "socket '" + path + "' names no body or offset frame of the model");
  }

  void ReadOwner(const XMLElement* owner, const BodyFrame& frame) {
    if (const XMLElement* set = owner->FirstChildElement("attached_geometry"))
      for (const XMLElement* g = set->FirstChildElement(); g; g = g->NextSiblingElement()) ReadGeometry(g, frame);
    if (!Is(owner, "PhysicalOffsetFrame"))  // a body's own offset frames carry theirs
      if (const XMLElement* comps = owner->FirstChildElement("components"))
        for (const XMLElement* f = comps->FirstChildElement("PhysicalOffsetFrame"); f; f = f->NextSiblingElement("PhysicalOffsetFrame"))
          ReadOwner(f, Frame(f));
  }

  void ReadGeometry(const XMLElement* g, const BodyFrame& owner) {
    AttachedGeometry a;
    a.name = Name(g);
    a.source_line = g->GetLineNum();
    const std::string tag = g->Name();
    if (tag == "Mesh") {
      a.shape = GeometryShape::kMesh;
      a.mesh_file = x_.TextOf(g, "mesh_file");
      if (a.mesh_file.empty()) return;  // OpenSim draws nothing for an unnamed mesh
    } else if (tag == "Sphere") {
      a.shape = GeometryShape::kSphere;
      const double r = x_.NumberOf(g, "radius", 1);
      a.dimensions = {r, r, r};
    } else if (tag == "Cylinder") {
      a.shape = GeometryShape::kCylinder;
      a.dimensions = {x_.NumberOf(g, "radius", 0.5), x_.NumberOf(g, "half_height", 0.5), 0};
    } else if (tag == "Brick") {
      a.shape = GeometryShape::kBrick;
      a.dimensions = x_.Vec3Of(g, "half_lengths", Eigen::Vector3d(0.1, 0.1, 0.1));
    } else if (tag == "Ellipsoid") {
      a.shape = GeometryShape::kEllipsoid;
      a.dimensions = x_.Vec3Of(g, "radii", Eigen::Vector3d(0.5, 0.5, 0.5));
    } else {
      return;  // frame axes, arrows, lines: decorations OpenSim's GUI draws, not the body
    }
    a.scale = x_.Vec3Of(g, "scale_factors", Eigen::Vector3d::Ones());
    if (const XMLElement* look = g->FirstChildElement("Appearance")) {
      if (!x_.BoolOf(look, "visible", true)) return;
      const Eigen::Vector3d c = x_.Vec3Of(look, "color", Eigen::Vector3d::Ones());
      a.rgba = {c.x(), c.y(), c.z(), x_.NumberOf(look, "opacity", 1.0)};
    }
    const std::string socket = x_.TextOf(g, "socket_frame", "..");
    const BodyFrame f = socket == ".." ? owner : Resolve(g, socket);
    a.body = f.body;
    a.X_BG = f.X_BF;
    out_.push_back(std::move(a));
  }

  // 3.x display geometry.
  void ReadVisibleObject(const XMLElement* b, const BodyFrame& body) {
    const XMLElement* vo = b->FirstChildElement("VisibleObject");
    if (!vo) return;
    const Eigen::Vector3d scale = x_.Vec3Of(vo, "scale_factors", Eigen::Vector3d::Ones());
    bool any = false;
    if (const XMLElement* gs = vo->FirstChildElement("GeometrySet"))
      for (const XMLElement* d = Objects(gs); d; d = d->NextSiblingElement()) {
        if (!Is(d, "DisplayGeometry")) continue;
        AttachedGeometry a;
        a.name = Name(d);
        a.source_line = d->GetLineNum();
        a.body = body.body;
        a.mesh_file = x_.TextOf(d, "geometry_file");
        if (a.mesh_file.empty()) continue;
        a.scale = scale.cwiseProduct(x_.Vec3Of(d, "scale_factors", Eigen::Vector3d::Ones()));
        if (const XMLElement* t = d->FirstChildElement("transform")) {
          const std::vector<double> v = x_.Numbers(t);
          if (v.size() != 6) x_.Fail(t, "<transform> must hold 6 numbers (x-y-z angles, then the translation), found " + std::to_string(v.size()));
          a.X_BG = internal::FromXyzBodyRotation({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
        }
        const Eigen::Vector3d c = x_.Vec3Of(d, "color", Eigen::Vector3d::Ones());
        a.rgba = {c.x(), c.y(), c.z(), x_.NumberOf(d, "opacity", 1.0)};
        out_.push_back(std::move(a));
        any = true;
      }
    if (any) return;
    if (const XMLElement* files = vo->FirstChildElement("geometry_files")) {
      const std::string text = x_.Text(files);
      std::size_t i = 0;
      while (i < text.size()) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        std::size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        if (j > i) {
          AttachedGeometry a;
          a.name = a.mesh_file = text.substr(i, j - i);
          a.source_line = files->GetLineNum();
          a.body = body.body;
          a.scale = scale;
          out_.push_back(std::move(a));
        }
        i = j;
      }
    }
  }

  internal::OsimXml x_;
  const Model& model_;
  std::map<std::string, std::pair<const XMLElement*, int>> pending_;
  std::map<std::string, BodyFrame> resolved_;
  int depth_ = 0;
  std::vector<AttachedGeometry> out_;
};

}  // namespace

namespace internal {
std::vector<AttachedGeometry> ReadModelGeometry(const std::string& osim_path, const tinyxml2::XMLDocument& doc, const Model& model) {
  const XMLElement* root = doc.RootElement();
  const XMLElement* m = root ? root->FirstChildElement("Model") : nullptr;
  if (!m) throw ParseError(osim_path, root ? root->GetLineNum() : 0, 0, "not an OpenSim model: no <Model> under the root element");
  return GeometryReader(osim_path, model).Read(m);
}
}  // namespace internal

std::string FindMeshFile(const std::string& mesh_file, const std::string& osim_path, const std::vector<std::string>& search_dirs) {
  std::error_code ec;
  const fs::path name(mesh_file);
  if (name.is_absolute()) return fs::exists(name, ec) ? name.string() : "";
  const fs::path dir = fs::path(osim_path).parent_path();
  std::vector<fs::path> candidates = {dir / name, dir / "Geometry" / name, dir / "geometry" / name};
  for (const std::string& d : search_dirs) candidates.push_back(fs::path(d) / name);
  for (const fs::path& p : candidates)
    if (fs::is_regular_file(p, ec)) return p.string();
  return "";
}

}  // namespace msk
