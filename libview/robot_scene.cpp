// The robot in the scene (trial_scene.hpp): every link of the URDF tree moved by
// X_GL = X_GW · X_WL(q) (robot_visuals.hpp), its visuals as children; the handle as a
// cylinder through the grip point on the tip link.
#include <map>

#include "view/mesh_files.hpp"
#include "view/shapes.hpp"
#include "view/trial_scene.hpp"

namespace view {

void AddRobot(Scene& scene, const RobotMotion& motion, SceneNotes& notes) {
  const RobotVisualModel& robot = *motion.robot;
  const std::size_t frames = scene.times.size();
  if (static_cast<std::size_t>(motion.joints.rows()) != frames || motion.joints.cols() != static_cast<Eigen::Index>(motion.joint_names.size()))
    throw std::invalid_argument("view::AddRobot: joints must be frames × joint names");
  const int root = scene.AddNode(MakeNode("robot", -1, -1));
  std::vector<int> link_node(robot.links.size());
  for (std::size_t i = 0; i < robot.links.size(); ++i) link_node[i] = scene.AddNode(MakeNode("link:" + robot.links[i].name, root, -1));
  std::map<std::string, double> q;
  std::vector<Transform> X_WL;
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t j = 0; j < motion.joint_names.size(); ++j) q[motion.joint_names[j]] = motion.joints(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(j));
    CalcLinkPoses(robot, q, X_WL);
    for (std::size_t i = 0; i < robot.links.size(); ++i) {
      const Transform X = motion.X_GW * X_WL[i];
      auto& T = scene.TrackOf(link_node[i], TrackPath::kTranslation).values;
      T.insert(T.end(), {static_cast<float>(X.translation().x()), static_cast<float>(X.translation().y()), static_cast<float>(X.translation().z())});
      const Eigen::Quaterniond r(X.linear());
      auto& R = scene.TrackOf(link_node[i], TrackPath::kRotation).values;
      R.insert(R.end(), {static_cast<float>(r.x()), static_cast<float>(r.y()), static_cast<float>(r.z()), static_cast<float>(r.w())});
    }
  }
  const int grey = scene.AddMaterial(MakeMaterial("robot", Eigen::Vector4f(0.55f, 0.57f, 0.6f, 1.0f), 0.3f, 0.5f));
  std::map<std::string, int> colour_material;
  auto material_for = [&](const Eigen::Vector4f& c) {
    const std::string key = std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + "," + std::to_string(c[3]);
    auto it = colour_material.find(key);
    if (it == colour_material.end()) it = colour_material.emplace(key, scene.AddMaterial(MakeMaterial("robot " + key, c, 0.3f, 0.5f))).first;
    return it->second;
  };
  notes.lines.insert(notes.lines.end(), robot.notes.begin(), robot.notes.end());
  for (const RobotVisual& v : robot.visuals) {
    Node n;
    n.name = "visual:" + robot.links[static_cast<std::size_t>(v.link)].name;
    n.parent = link_node[static_cast<std::size_t>(v.link)];
    n.translation = v.X_LV.translation();
    n.rotation = Eigen::Quaterniond(v.X_LV.linear());
    const int holder = scene.AddNode(n);
    if (v.shape == VisualShape::kMesh && !v.mesh_path.empty()) {
      for (FileMesh& fm : ReadMeshFile(v.mesh_path)) {
        fm.mesh.material = v.has_colour ? material_for(v.rgba) : fm.has_colour ? material_for(fm.rgba) : grey;
        Node part;
        part.name = n.name + "/" + fm.mesh.name;
        part.parent = holder;
        part.scale = v.size;
        part.mesh = scene.AddMesh(std::move(fm.mesh));
        scene.AddNode(part);
      }
      ++notes.meshes_drawn;
      continue;
    }
    Node part;
    part.name = n.name + "/shape";
    part.parent = holder;
    Mesh m;
    switch (v.shape) {
      case VisualShape::kMesh:  // not found: a 6 cm box stands in
        ++notes.meshes_missing;
        m = UnitBox();
        part.scale = {0.03, 0.03, 0.03};
        break;
      case VisualShape::kBox:
        m = UnitBox();
        part.scale = v.size / 2;
        break;
      case VisualShape::kCylinder:  // URDF cylinders run along z; ours along y
        m = UnitCylinder(16, true);
        part.rotation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
        part.scale = {v.size.x(), v.size.y(), v.size.x()};
        break;
      case VisualShape::kSphere:
        m = UnitSphere();
        part.scale = Eigen::Vector3d::Constant(v.size.x());
        break;
    }
    m.material = v.has_colour ? material_for(v.rgba) : grey;
    part.mesh = scene.AddMesh(std::move(m));
    scene.AddNode(part);
  }
  if (motion.has_handle) {
    const int tip = robot.FindLink(motion.tip_link);
    if (tip < 0) throw std::invalid_argument("view::AddRobot: the tip link '" + motion.tip_link + "' is not in the URDF");
    // A 12 cm × 2 cm grip along the sensor's axis (z) centred on the grip point, as handle.json's
    // nominal handle.
    Node h;
    h.name = "handle";
    h.parent = link_node[static_cast<std::size_t>(tip)];
    const Transform X_LG = motion.X_ES * Eigen::Translation3d(motion.grip_point);
    h.translation = X_LG.translation();
    h.rotation = Eigen::Quaterniond(X_LG.linear()) * Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
    h.scale = {0.02, 0.12, 0.02};
    Mesh m = UnitCylinder(16, true);
    m.name = "handle";
    m.material = scene.AddMaterial(MakeMaterial("handle", Eigen::Vector4f(0.15f, 0.15f, 0.17f, 1.0f)));
    h.mesh = scene.AddMesh(std::move(m));
    scene.AddNode(h);
  }
}

}  // namespace view
