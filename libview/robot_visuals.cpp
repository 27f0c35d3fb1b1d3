#include "view/robot_visuals.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <functional>

#include "msk/core/error.hpp"

namespace view {
namespace {
namespace fs = std::filesystem;

Transform ToTransform(const urdf::Pose& p) {
  Transform X = Transform::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

// package://pkg/rest → rest under the URDF's folder or one of its parents (a description
// package's layout: pkg/urdf/robot.urdf beside pkg/meshes/…); file:// and relative names
// against the URDF's folder. A missing file is looked for under other mesh extensions (a
// description that names .DAE where only the .STL was kept).
std::string FindMesh(const std::string& name, const fs::path& urdf_dir, std::string& note) {
  std::vector<fs::path> candidates;
  if (name.rfind("package://", 0) == 0) {
    const std::string rest = name.substr(10);
    const std::size_t slash = rest.find('/');
    const fs::path rel = slash == std::string::npos ? fs::path(rest) : fs::path(rest.substr(slash + 1));
    for (fs::path d = urdf_dir; ; d = d.parent_path()) {
      candidates.push_back(d / rel);
      if (slash != std::string::npos) candidates.push_back(d / rest);
      if (d == d.parent_path() || candidates.size() > 8) break;
    }
  } else if (name.rfind("file://", 0) == 0) {
    candidates.push_back(fs::path(name.substr(7)));
  } else {
    candidates.push_back(fs::path(name).is_absolute() ? fs::path(name) : urdf_dir / name);
  }
  std::error_code ec;
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.string();
  for (const fs::path& c : candidates)
    for (const char* ext : {".dae", ".DAE", ".stl", ".STL", ".obj", ".OBJ"}) {
      fs::path alt = c;
      alt.replace_extension(ext);
      if (fs::is_regular_file(alt, ec)) {
        note = "mesh '" + name + "' not found; drawn from " + alt.string();
        return alt.string();
      }
    }
  note = "mesh '" + name + "' not found (looked under " + urdf_dir.string() + "); a box stands in for it";
  return "";
}

class Silence : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

}  // namespace

int RobotVisualModel::FindLink(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

RobotVisualModel ReadRobotVisuals(const std::string& urdf_path) {
  Silence silence;
  console_bridge::useOutputHandler(&silence);
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDFFile(urdf_path);
  } catch (...) {
    console_bridge::restorePreviousOutputHandler();
    throw;
  }
  console_bridge::restorePreviousOutputHandler();
  if (!urdf || !urdf->getRoot()) throw msk::ParseError(urdf_path, "not a valid URDF" + (silence.errors.empty() ? std::string() : ": " + silence.errors));
  RobotVisualModel r;
  r.name = urdf->getName();
  const fs::path dir = fs::path(urdf_path).parent_path();
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& link, int parent) {
    RobotLink L;
    L.name = link.name;
    L.parent = parent;
    if (link.parent_joint) {
      const urdf::Joint& j = *link.parent_joint;
      L.joint = j.name;
      L.X_PJ = ToTransform(j.parent_to_joint_origin_transform);
      L.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
      if (L.axis.norm() > 0) L.axis.normalize();
      L.joint_type = (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) ? 1 : j.type == urdf::Joint::PRISMATIC ? 2 : 0;
    }
    const int index = static_cast<int>(r.links.size());
    r.links.push_back(L);
    for (const auto& v : link.visual_array) {
      if (!v || !v->geometry) continue;
      RobotVisual rv;
      rv.link = index;
      rv.X_LV = ToTransform(v->origin);
      if (v->material && (v->material->color.r != 0 || v->material->color.g != 0 || v->material->color.b != 0 || v->material->color.a != 1)) {
        rv.rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
        rv.has_colour = true;
      }
      switch (v->geometry->type) {
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(*v->geometry);
          rv.shape = VisualShape::kMesh;
          rv.mesh_name = m.filename;
          rv.size = {m.scale.x, m.scale.y, m.scale.z};
          std::string note;
          rv.mesh_path = FindMesh(m.filename, dir, note);
          if (!note.empty()) r.notes.push_back(urdf_path + ": link '" + link.name + "': " + note);
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*v->geometry);
          rv.shape = VisualShape::kBox;
          rv.size = {b.dim.x, b.dim.y, b.dim.z};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
          rv.shape = VisualShape::kCylinder;
          rv.size = {c.radius, c.length, 0};
          break;
        }
        case urdf::Geometry::SPHERE: {
          rv.shape = VisualShape::kSphere;
          rv.size = {static_cast<const urdf::Sphere&>(*v->geometry).radius, 0, 0};
          break;
        }
      }
      r.visuals.push_back(rv);
    }
    for (const auto& child : link.child_links) visit(*child, index);
  };
  visit(*urdf->getRoot(), -1);
  return r;
}

void CalcLinkPoses(const RobotVisualModel& robot, const std::map<std::string, double>& joints, std::vector<Transform>& X_WL) {
  X_WL.resize(robot.links.size());
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const RobotLink& L = robot.links[i];
    Transform X_PL = L.X_PJ;
    if (L.joint_type != 0) {
      const auto it = joints.find(L.joint);
      const double q = it == joints.end() ? 0.0 : it->second;
      if (L.joint_type == 1) X_PL.rotate(Eigen::AngleAxisd(q, L.axis));
      else X_PL.translate(q * L.axis);
    }
    X_WL[i] = L.parent < 0 ? X_PL : X_WL[static_cast<std::size_t>(L.parent)] * X_PL;
  }
}

}  // namespace view
