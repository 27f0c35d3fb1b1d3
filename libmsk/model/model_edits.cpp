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

}  // namespace msk
