#include "msk/model/model_edits.hpp"

#include <algorithm>
#include <stdexcept>

#include "msk/model/joint_axes.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/model/path_point.hpp"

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

Model KeepMuscles(Model model, const std::vector<std::string>& names) {
  for (const auto& n : names) (void)model.GetMuscle(n);  // throws listing the muscles
  model.muscles.erase(std::remove_if(model.muscles.begin(), model.muscles.end(),
                                     [&](const Muscle& mu) { return std::find(names.begin(), names.end(), mu.name) == names.end(); }),
                      model.muscles.end());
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

Model WeldJoints(const Model& source, const std::vector<std::string>& names) {
  Model model = source;
  const Eigen::VectorXd q0 = source.DefaultCoordinates();
  std::vector<char> removed(static_cast<size_t>(source.num_coordinates()), 0);
  for (const std::string& name : names) {
    const int k = model.GetJoint(name);
    Joint& j = model.joints[static_cast<size_t>(k)];
    j.X_PF = j.X_PF * CalcJointTransform(source, k, q0);
    for (int c : j.coordinates) removed[static_cast<size_t>(c)] = 1;
    j.coordinates.clear();
    j.type = JointType::kWeld;
    j.axes = StandardJointAxes(JointType::kWeld, {});
  }
  // New coordinate indices (−1: removed).
  std::vector<int> index(removed.size(), -1);
  std::vector<Coordinate> kept;
  for (size_t c = 0; c < removed.size(); ++c)
    if (!removed[c]) index[c] = static_cast<int>(kept.size()), kept.push_back(model.coordinates[c]);
  auto map = [&](int c) { return c < 0 ? -1 : index[static_cast<size_t>(c)]; };
  // Couplers: one whose dependent went goes; one whose independent went locks its dependent.
  std::vector<CouplerConstraint> couplers;
  for (const CouplerConstraint& c : model.couplers) {
    if (removed[static_cast<size_t>(c.dependent)]) continue;
    if (removed[static_cast<size_t>(c.independent)]) {
      Coordinate& d = kept[static_cast<size_t>(map(c.dependent))];
      d.default_value = q0[c.dependent];
      d.locked = true;
      continue;
    }
    CouplerConstraint k = c;
    k.dependent = map(c.dependent);
    k.independent = map(c.independent);
    couplers.push_back(k);
  }
  for (Coordinate& c : kept) c.coupler = -1;
  for (size_t k = 0; k < couplers.size(); ++k) kept[static_cast<size_t>(couplers[k].dependent)].coupler = static_cast<int>(k);
  for (Joint& j : model.joints) {
    for (int& c : j.coordinates) c = map(c);
    for (TransformAxis& a : j.axes) a.coordinate = map(a.coordinate);
  }
  auto fix_path = [&](PathDescription& path) {
    std::vector<PathPoint> points;
    for (PathPoint p : path.points) {
      if (p.type == PathPointType::kConditional && removed[static_cast<size_t>(p.coordinate)]) {
        if (!PathPointActive(p, q0)) continue;
        p.type = PathPointType::kFixed;
        p.coordinate = -1;
      }
      if (p.type == PathPointType::kMoving) {
        bool any = false;
        for (int c : p.location_coordinates) any = any || (c >= 0 && removed[static_cast<size_t>(c)]);
        if (any) {
          p.location = PathPointLocation(p, q0);
          p.type = PathPointType::kFixed;
          p.location_coordinates = {-1, -1, -1};
        }
      }
      p.coordinate = map(p.coordinate);
      for (int& c : p.location_coordinates) c = map(c);
      points.push_back(p);
    }
    path.points = std::move(points);
  };
  for (Muscle& m : model.muscles) fix_path(m.path);
  for (OtherForce& f : model.other_forces) fix_path(f.path);
  for (Actuator& a : model.actuators) fix_path(a.path);
  model.actuators.erase(std::remove_if(model.actuators.begin(), model.actuators.end(),
                                       [&](const Actuator& a) { return a.type == ActuatorType::kCoordinate && removed[static_cast<size_t>(a.coordinate)]; }),
                        model.actuators.end());
  for (Actuator& a : model.actuators) a.coordinate = map(a.coordinate);
  model.coordinate_limit_forces.erase(std::remove_if(model.coordinate_limit_forces.begin(), model.coordinate_limit_forces.end(),
                                                     [&](const CoordinateLimitForce& f) { return removed[static_cast<size_t>(f.coordinate)]; }),
                                      model.coordinate_limit_forces.end());
  for (CoordinateLimitForce& f : model.coordinate_limit_forces) f.coordinate = map(f.coordinate);
  model.coordinates = std::move(kept);
  model.couplers = std::move(couplers);
  model.Finalize();
  return model;
}

}  // namespace msk
