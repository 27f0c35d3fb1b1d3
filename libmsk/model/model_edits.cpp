#include "msk/model/model_edits.hpp"

#include <algorithm>
#include <stdexcept>

namespace msk {

Model LockCoordinates(Model model, const std::map<std::string, double>& values) {
  for (const auto& [name, value] : values) {
    Coordinate& c = model.coordinates[model.GetCoordinate(name)];
    if (c.coupler >= 0) throw std::invalid_argument("coordinate '" + name + "' is coupler-dependent and cannot be locked");
    c.locked = true;
    c.default_value = value;
  }
  model.Finalize();
  return model;
}

Model RemoveMuscles(Model model, const std::vector<std::string>& names) {
  for (const auto& n : names) model.muscles.erase(model.muscles.begin() + model.GetMuscle(n));
  return model;
}

Model SetBodyMassProperties(Model model, const std::string& body, double mass, const Eigen::Vector3d& mass_center,
                            const Eigen::Matrix3d& inertia) {
  if (!(mass >= 0)) throw std::invalid_argument("mass of body '" + body + "' must not be negative");
  if ((inertia - inertia.transpose()).norm() > 1e-12 * (1.0 + inertia.norm()))
    throw std::invalid_argument("inertia of body '" + body + "' must be symmetric");
  Body& b = model.bodies[model.GetBody(body)];
  b.mass = mass;
  b.mass_center = mass_center;
  b.inertia = inertia;
  return model;
}

std::vector<std::string> PlaceholderBodies(const Model& model, double mass_below) {
  std::vector<std::string> names;
  for (size_t b = 1; b < model.bodies.size(); ++b)  // body 0 is ground
    if (model.bodies[b].mass < mass_below) names.push_back(model.bodies[b].name);
  return names;
}

Model SetPlaceholderMassProperties(Model model, double value, double mass_below) {
  if (!(value >= 0)) throw std::invalid_argument("placeholder mass properties must not be negative");
  for (const std::string& name : PlaceholderBodies(model, mass_below)) {
    Body& b = model.bodies[model.GetBody(name)];
    b.mass = value;
    b.inertia = value * Eigen::Matrix3d::Identity();
  }
  return model;
}

Model ScaleBody(Model model, const std::string& body, double factor) {
  if (!(factor > 0)) throw std::invalid_argument("scale factor of body '" + body + "' must be positive");
  const int b = model.GetBody(body);
  model.bodies[b].mass_center *= factor;
  for (Joint& j : model.joints) {
    if (j.parent_body == b) j.X_PF.translation() *= factor;
    if (j.child_body == b) j.X_BM.translation() *= factor;
  }
  for (Marker& m : model.markers)
    if (m.body == b) m.location *= factor;
  auto scale_path = [&](PathDescription& path) {
    for (PathPoint& p : path.points) {
      if (p.body != b) continue;
      p.location *= factor;
      for (auto& f : p.location_functions) f = Function::Multiplier(f, factor);
    }
  };
  for (Muscle& m : model.muscles) scale_path(m.path);
  for (OtherForce& f : model.other_forces) scale_path(f.path);
  for (WrapObject& w : model.wrap_objects) {
    if (w.body != b) continue;
    w.X_BW.translation() *= factor;
    w.radius *= factor;
    w.length *= factor;
    w.dimensions *= factor;
    w.inner_radius *= factor;
    w.outer_radius *= factor;
  }
  return model;
}

namespace {
int JointByName(const Model& model, const std::string& name) {
  for (size_t j = 0; j < model.joints.size(); ++j)
    if (model.joints[j].name == name) return static_cast<int>(j);
  std::string all;
  for (const auto& j : model.joints) all += (all.empty() ? "" : ", ") + j.name;
  throw std::invalid_argument("no joint '" + name + "'; joints are: " + all);
}
}  // namespace

double SegmentLength(const Model& model, const std::string& proximal_joint, const std::string& distal_joint) {
  const Joint& p = model.joints[JointByName(model, proximal_joint)];
  const Joint& d = model.joints[JointByName(model, distal_joint)];
  if (p.child_body != d.parent_body)
    throw std::invalid_argument("joints '" + proximal_joint + "' and '" + distal_joint + "' do not share a body");
  return (d.X_PF.translation() - p.X_BM.translation()).norm();
}

Model ScaleArm(Model model, double humerus_length, double ulna_length) {
  if (!(humerus_length > 0) || !(ulna_length > 0)) throw std::invalid_argument("segment lengths must be positive");
  const double humerus = humerus_length / SegmentLength(model, "shoulder2", "elbow");
  const double ulna = ulna_length / SegmentLength(model, "elbow", "radioulnar");
  model = ScaleBody(std::move(model), "humerus", humerus);
  model = ScaleBody(std::move(model), "ulna", ulna);
  return ScaleBody(std::move(model), "radius", ulna);  // radius in proportion to the ulna (Appendix A)
}

}  // namespace msk
