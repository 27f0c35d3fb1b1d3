// The arm in the scene (trial_scene.hpp): one node per body moved by its pose in ground,
// X_GB(q) (msk/model/kinematics), with the body's geometry as children at X_BG; muscles as
// chains of unit-cylinder segments along the wrapped path (msk/path/geometry_path), with arcs
// on the wrap surfaces between tangent points so that a path round a cylinder looks round.
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "msk/path/geometry_path.hpp"
#include "msk/path/moment_arm.hpp"
#include "view/mesh_files.hpp"
#include "view/shapes.hpp"
#include "view/trial_scene.hpp"

namespace view {
namespace {
constexpr double kPi = 3.14159265358979323846;

void PutPose(Scene& scene, int node, const Eigen::Vector3d& t, const Eigen::Quaterniond& r, const Eigen::Vector3d& s) {
  auto& T = scene.TrackOf(node, TrackPath::kTranslation).values;
  T.insert(T.end(), {static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(t.z())});
  const Eigen::Quaterniond q = r.normalized();
  auto& R = scene.TrackOf(node, TrackPath::kRotation).values;
  R.insert(R.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()), static_cast<float>(q.w())});
  auto& S = scene.TrackOf(node, TrackPath::kScale).values;
  S.insert(S.end(), {static_cast<float>(s.x()), static_cast<float>(s.y()), static_cast<float>(s.z())});
}

// Points strictly between tangent points r1 and r2 (surface frame W) along the surface: the
// helix on a cylinder (z its axis) or the great circle on a sphere, going the way round whose
// length is nearer the wrap's surface length; on an ellipsoid the chord pushed out onto it.
void Arc(const msk::WrapObject& w, const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double surface_length, int n, std::vector<Eigen::Vector3d>& out) {
  if (w.shape == msk::WrapShape::kCylinder) {
    const double a1 = std::atan2(r1.y(), r1.x()), a2 = std::atan2(r2.y(), r2.x());
    double d = std::remainder(a2 - a1, 2 * kPi);
    const double alt = d > 0 ? d - 2 * kPi : d + 2 * kPi;
    const double dz = r2.z() - r1.z();
    if (std::abs(std::hypot(w.radius * alt, dz) - surface_length) < std::abs(std::hypot(w.radius * d, dz) - surface_length)) d = alt;
    const double rho1 = r1.head<2>().norm(), rho2 = r2.head<2>().norm();
    for (int k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / (n + 1), a = a1 + s * d, rho = rho1 + s * (rho2 - rho1);
      out.emplace_back(rho * std::cos(a), rho * std::sin(a), r1.z() + s * dz);
    }
  } else if (w.shape == msk::WrapShape::kSphere && r1.norm() > 0 && r2.norm() > 0) {
    const Eigen::Vector3d u1 = r1.normalized(), u2 = r2.normalized();
    double angle = std::acos(std::clamp(u1.dot(u2), -1.0, 1.0));
    Eigen::Vector3d axis = u1.cross(u2);
    if (axis.norm() < 1e-12) return;
    axis.normalize();
    if (std::abs(w.radius * (2 * kPi - angle) - surface_length) < std::abs(w.radius * angle - surface_length)) angle -= 2 * kPi;
    for (int k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / (n + 1);
      out.push_back((r1.norm() + s * (r2.norm() - r1.norm())) * (Eigen::AngleAxisd(s * angle, axis) * u1));
    }
  } else if (w.shape == msk::WrapShape::kEllipsoid) {
    for (int k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / (n + 1);
      Eigen::Vector3d p = r1 + s * (r2 - r1);
      const double e = p.cwiseQuotient(w.dimensions).norm();  // 1 on the surface
      if (e > 0 && e < 1) p /= e;
      out.push_back(p);
    }
  }
}

// The drawn polyline of a path: its nodes in ground, with arcs inserted over each wrap.
void Polyline(const msk::Model& model, const msk::PathDescription& path, const msk::PathScratch& scratch, const msk::KinematicsWorkspace& ws,
              int arc_points, std::vector<Eigen::Vector3d>& out) {
  out.clear();
  std::vector<Eigen::Vector3d> arc;
  for (std::size_t i = 0; i < scratch.nodes.size(); ++i) {
    const msk::PathNode& n = scratch.nodes[i];
    if (n.second && i > 0 && n.wrap >= 0) {
      const msk::WrapObject& w = model.wrap_objects[static_cast<std::size_t>(path.wraps[static_cast<std::size_t>(n.wrap)].wrap_object)];
      const msk::Transform X_GW = ws.X_GB[static_cast<std::size_t>(w.body)] * w.X_BW;
      arc.clear();
      Arc(w, X_GW.inverse() * scratch.nodes[i - 1].p_G, X_GW.inverse() * n.p_G, n.surface_length, arc_points, arc);
      for (const auto& p : arc) out.push_back(X_GW * p);
    }
    out.push_back(n.p_G);
  }
}

// Blue-grey at rest to red at full activation, as OpenSim's GUI shades muscles, but through
// √a: the activations of an everyday task (0.02–0.2) would otherwise all look alike. The
// viewer (viewer_page.cpp) applies the same map per frame.
Eigen::Vector4f ActivationColour(double a) {
  const float s = static_cast<float>(std::sqrt(std::clamp(a, 0.0, 1.0)));
  return {0.35f + 0.55f * s, 0.35f - 0.25f * s, 0.55f - 0.45f * s, 1.0f};
}

}  // namespace

void SegmentPose(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, Eigen::Quaterniond& rotation, Eigen::Vector3d& scale) {
  const Eigen::Vector3d d = b - a;
  const double L = d.norm();
  rotation = L > 1e-12 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), d / L) : Eigen::Quaterniond::Identity();
  scale = {r, L, r};
}

void AddArm(Scene& scene, const ArmMotion& arm, const SceneOptions& options, SceneNotes& notes) {
  const msk::Model& model = *arm.model;
  const std::size_t frames = scene.times.size();
  if (static_cast<std::size_t>(arm.q.rows()) != frames || arm.q.cols() != model.num_coordinates())
    throw std::invalid_argument("view::AddArm: q must be frames × coordinates");
  const int root = scene.AddNode(MakeNode("arm", -1, -1));
  // Bodies, each moved by its pose in ground; in the same pass over the frames (one
  // CalcBodyPoses each) every muscle's wrapped path, drawn below once the longest is known.
  std::vector<int> body_node(static_cast<std::size_t>(model.num_bodies()));
  for (int b = 0; b < model.num_bodies(); ++b) {
    Node n;
    n.name = "body:" + model.bodies[static_cast<std::size_t>(b)].name;
    n.parent = root;
    body_node[static_cast<std::size_t>(b)] = scene.AddNode(n);
  }
  msk::PathWorkspace ws(model);
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> lines(model.muscles.size(), std::vector<std::vector<Eigen::Vector3d>>(frames));
  for (std::size_t f = 0; f < frames; ++f) {
    const Eigen::VectorXd q = arm.q.row(static_cast<Eigen::Index>(f)).transpose();
    msk::CalcBodyPoses(model, ws.kinematics, q);
    for (int b = 1; b < model.num_bodies(); ++b) {
      const msk::Transform& X = ws.kinematics.X_GB[static_cast<std::size_t>(b)];
      PutPose(scene, body_node[static_cast<std::size_t>(b)], X.translation(), Eigen::Quaterniond(X.linear()), Eigen::Vector3d::Ones());
    }
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      msk::CalcPathLength(model, model.muscles[m].path, ws.kinematics, q, ws.path, ws.convention);
      Polyline(model, model.muscles[m].path, ws.path, ws.kinematics, options.wrap_arc_points, lines[m][f]);
    }
  }
  // Geometry: the model's meshes where found, else one stand-in per body — a stick from the
  // body's origin to each child joint (a sphere for a body with none).
  const int bone = scene.AddMaterial(MakeMaterial("bone", Eigen::Vector4f(0.93f, 0.89f, 0.80f, 1.0f)));
  const int standin = scene.AddMaterial(MakeMaterial("stand-in", Eigen::Vector4f(0.75f, 0.72f, 0.65f, 0.6f)));
  std::map<std::string, std::vector<int>> mesh_cache;
  std::vector<char> missing(static_cast<std::size_t>(model.num_bodies()), 0);
  std::map<int, std::vector<std::string>> missing_names;
  for (const msk::AttachedGeometry& g : model.geometry) {
    Node n;
    n.name = g.name.empty() ? g.mesh_file : g.name;
    n.parent = body_node[static_cast<std::size_t>(g.body)];
    n.translation = g.X_BG.translation();
    n.rotation = Eigen::Quaterniond(g.X_BG.linear());
    n.scale = g.scale;
    const bool white = (g.rgba.head<3>() - Eigen::Vector3d::Ones()).norm() < 1e-9;  // OpenSim's default: draw as bone
    int material = bone;
    if (!white || g.rgba[3] < 1) material = scene.AddMaterial(MakeMaterial(n.name, g.rgba.cast<float>()));
    if (g.shape != msk::GeometryShape::kMesh) {
      static const char* kName[] = {"", "sphere", "cylinder", "box", "ellipsoid"};
      Mesh m = g.shape == msk::GeometryShape::kCylinder ? UnitCylinder(16, true) : g.shape == msk::GeometryShape::kBrick ? UnitBox() : UnitSphere();
      m.name = kName[static_cast<int>(g.shape)];
      m.material = material;
      Eigen::Vector3d size = g.dimensions;
      if (g.shape == msk::GeometryShape::kCylinder) size = {g.dimensions.x(), 2 * g.dimensions.y(), g.dimensions.x()};
      n.scale = g.scale.cwiseProduct(size);
      n.mesh = scene.AddMesh(std::move(m));
      scene.AddNode(n);
      continue;
    }
    const std::string path = msk::FindMeshFile(g.mesh_file, arm.osim_path, arm.geometry_dirs);
    if (path.empty()) {
      missing[static_cast<std::size_t>(g.body)] = 1;
      missing_names[g.body].push_back(g.mesh_file);
      ++notes.meshes_missing;
      continue;
    }
    auto it = mesh_cache.find(path + "#" + std::to_string(material));
    if (it == mesh_cache.end()) {
      std::vector<int> meshes;
      for (FileMesh& fm : ReadMeshFile(path)) {
        fm.mesh.material = material;
        meshes.push_back(scene.AddMesh(std::move(fm.mesh)));
      }
      it = mesh_cache.emplace(path + "#" + std::to_string(material), meshes).first;
    }
    ++notes.meshes_drawn;
    if (it->second.size() == 1) {
      n.mesh = it->second[0];
      scene.AddNode(n);
    } else {
      const int holder = scene.AddNode(n);
      for (int m : it->second) scene.AddNode(MakeNode(n.name + "/" + scene.meshes[static_cast<std::size_t>(m)].name, holder, m));
    }
  }
  int stick = -1, ball = -1;
  for (int b = 1; b < model.num_bodies(); ++b) {
    if (!missing[static_cast<std::size_t>(b)]) continue;
    std::string names;
    for (const auto& s : missing_names[b]) names += (names.empty() ? "" : ", ") + s;
    notes.lines.push_back(arm.osim_path + ": body '" + model.bodies[static_cast<std::size_t>(b)].name + "': mesh file(s) not found: " + names +
                          " (looked beside the model, in its Geometry/ and in " + std::to_string(arm.geometry_dirs.size()) +
                          " geometry folder(s)); a stand-in shape is drawn");
    bool any_child = false;
    for (const msk::Joint& j : model.joints) {
      if (j.parent_body != b) continue;
      const Eigen::Vector3d end = j.X_PF.translation();
      if (end.norm() < 1e-6) continue;
      if (stick < 0) {
        Mesh m = UnitCylinder(10);
        m.material = standin;
        stick = scene.AddMesh(std::move(m));
      }
      Node n;
      n.name = "stand-in:" + model.bodies[static_cast<std::size_t>(b)].name + ">" + j.name;
      n.parent = body_node[static_cast<std::size_t>(b)];
      n.mesh = stick;
      SegmentPose(Eigen::Vector3d::Zero(), end, 0.012, n.rotation, n.scale);
      scene.AddNode(n);
      any_child = true;
    }
    if (!any_child) {
      if (ball < 0) {
        Mesh m = UnitSphere();
        m.material = standin;
        ball = scene.AddMesh(std::move(m));
      }
      Node n;
      n.name = "stand-in:" + model.bodies[static_cast<std::size_t>(b)].name;
      n.parent = body_node[static_cast<std::size_t>(b)];
      n.mesh = ball;
      n.translation = model.bodies[static_cast<std::size_t>(b)].mass_center;
      n.scale = {0.03, 0.03, 0.03};
      scene.AddNode(n);
    }
  }
  // Model markers: small spheres fixed to their bodies.
  if (!model.markers.empty()) {
    Mesh m = UnitSphere(6, 10);
    m.material = scene.AddMaterial(MakeMaterial("model marker", Eigen::Vector4f(1.0f, 0.3f, 0.8f, 1.0f)));
    const int sphere = scene.AddMesh(std::move(m));
    for (const msk::Marker& mk : model.markers) {
      Node n;
      n.name = "marker:" + mk.name;
      n.parent = body_node[static_cast<std::size_t>(mk.body)];
      n.mesh = sphere;
      n.translation = mk.location;
      n.scale = Eigen::Vector3d::Constant(options.marker_radius * 0.75);
      scene.AddNode(n);
    }
  }
  // Muscles: as many segments as the longest polyline of each.
  if (model.muscles.empty()) return;
  Mesh tube = UnitCylinder(8);
  const int muscles_root = scene.AddNode(MakeNode("muscles", root, -1));
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    Material mat;
    mat.name = "muscle:" + model.muscles[m].name;
    bool known = arm.activation.rows() == static_cast<Eigen::Index>(frames) && arm.activation.cols() == static_cast<Eigen::Index>(model.muscles.size());
    if (known) {
      for (std::size_t f = 0; f < frames; ++f) {
        const double a = arm.activation(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(m));
        mat.activation.push_back(std::isfinite(a) ? static_cast<float>(std::clamp(a, 0.0, 1.0)) : 0.0f);
      }
      mat.rgba = ActivationColour(mat.activation.empty() ? 0.0 : mat.activation[0]);
    } else {
      mat.rgba = ActivationColour(0.0);
    }
    Mesh mesh = tube;
    mesh.name = mat.name;
    mesh.material = scene.AddMaterial(std::move(mat));
    const int mesh_index = scene.AddMesh(std::move(mesh));
    std::size_t segments = 0;
    for (const auto& l : lines[m]) segments = std::max(segments, l.size() > 0 ? l.size() - 1 : 0);
    const int group = scene.AddNode(MakeNode("muscle:" + model.muscles[m].name, muscles_root, -1));
    for (std::size_t s = 0; s < segments; ++s) {
      const int node = scene.AddNode(MakeNode("muscle:" + model.muscles[m].name + "/" + std::to_string(s), group, mesh_index));
      for (std::size_t f = 0; f < frames; ++f) {
        const auto& l = lines[m][f];
        Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
        Eigen::Vector3d scale = Eigen::Vector3d::Zero();  // a segment this frame's path does not have: hidden
        Eigen::Vector3d a = l.empty() ? Eigen::Vector3d::Zero() : l.back();
        if (s + 1 < l.size()) {
          a = l[s];
          SegmentPose(l[s], l[s + 1], options.muscle_radius, r, scale);
        }
        PutPose(scene, node, a, r, scale);
      }
    }
  }
}

void AddMarkers(Scene& scene, const std::vector<std::string>& names, const std::vector<Eigen::Matrix3Xd>& p_G, const SceneOptions& options) {
  if (names.empty()) return;
  if (p_G.size() != scene.times.size()) throw std::invalid_argument("view::AddMarkers: one position matrix per frame");
  const int root = scene.AddNode(MakeNode("markers", -1, -1));
  Mesh m = UnitSphere(6, 10);
  m.material = scene.AddMaterial(MakeMaterial("experimental marker", Eigen::Vector4f(0.1f, 0.8f, 1.0f, 1.0f)));
  const int sphere = scene.AddMesh(std::move(m));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int node = scene.AddNode(MakeNode("experimental:" + names[k], root, sphere));
    for (const auto& P : p_G) {
      const Eigen::Vector3d p = P.col(static_cast<Eigen::Index>(k));
      const bool seen = p.allFinite();
      PutPose(scene, node, seen ? p : Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
              Eigen::Vector3d::Constant(seen ? options.marker_radius : 0.0));
    }
  }
}

void AddLoads(Scene& scene, const std::vector<std::string>& names, const std::vector<Eigen::Matrix3Xd>& force, const std::vector<Eigen::Matrix3Xd>& point,
              const SceneOptions& options) {
  if (names.empty()) return;
  if (force.size() != scene.times.size() || point.size() != scene.times.size()) throw std::invalid_argument("view::AddLoads: one matrix per frame");
  double per_metre = options.newtons_per_metre;
  if (!(per_metre > 0)) {  // automatic: the largest force drawn 0.25 m long
    double largest = 0;
    for (const auto& F : force)
      for (Eigen::Index k = 0; k < F.cols(); ++k)
        if (F.col(k).allFinite()) largest = std::max(largest, F.col(k).norm());
    per_metre = largest > 0 ? largest / 0.25 : 1.0;
  }
  const int root = scene.AddNode(MakeNode("loads", -1, -1));
  Mesh m = UnitArrow(0.04f, 0.1f, 0.2f);
  m.material = scene.AddMaterial(MakeMaterial("load", Eigen::Vector4f(1.0f, 0.75f, 0.1f, 1.0f)));
  const int arrow = scene.AddMesh(std::move(m));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int node = scene.AddNode(MakeNode("load:" + names[k], root, arrow));
    for (std::size_t f = 0; f < force.size(); ++f) {
      const Eigen::Vector3d F = force[f].col(static_cast<Eigen::Index>(k)), P = point[f].col(static_cast<Eigen::Index>(k));
      Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      if (F.allFinite() && P.allFinite()) {
        const double length = F.norm() / per_metre;
        SegmentPose(P, P + F / per_metre, 1.0, r, s);
        s = {length, length, length};  // the arrow keeps its proportions
      }
      PutPose(scene, node, P.allFinite() ? P : Eigen::Vector3d::Zero(), r, s);
    }
  }
}

}  // namespace view
