#include "msk/id/coordinate_limit_force.hpp"

#include <cmath>
#include <stdexcept>

namespace msk {
namespace {

// Simbody's Function::Step(y0, y1, x0, x1): y0 before x0, y1 after x1, the quintic between.
double Step(double y0, double y1, double x0, double x1, double x) {
  if (x <= x0) return y0;
  if (x >= x1) return y1;
  const double s = (x - x0) / (x1 - x0);
  return y0 + (y1 - y0) * s * s * s * (10 + s * (6 * s - 15));
}

}  // namespace

double CoordinateLimitForce::Force(double q, double qdot) const {
  const double K_up = Step(0.0, k_upper, q_upper, q_upper + transition, q);
  const double K_low = Step(k_lower, 0.0, q_lower - transition, q_lower, q);
  const double f_up = -K_up * (q - q_upper), f_low = K_low * (q_lower - q);
  const double f_damp = -damping * ((k_upper != 0 ? K_up / k_upper : 0) + (k_lower != 0 ? K_low / k_lower : 0)) * qdot;
  return f_up + f_low + f_damp;
}

std::vector<CoordinateLimitForce> CoordinateLimitForcesOf(const Model& model) {
  std::vector<CoordinateLimitForce> out;
  for (const OtherForce& f : model.other_forces) {
    if (f.type != "CoordinateLimitForce") continue;
    const auto applies = f.properties.find("appliesForce");
    if (applies != f.properties.end() && applies->second == 0) continue;
    const auto name = f.text.find("coordinate");
    if (name == f.text.end()) throw std::invalid_argument("CoordinateLimitForce " + f.name + " names no coordinate");
    CoordinateLimitForce c;
    c.name = f.name;
    c.coordinate = model.FindCoordinate(name->second);
    if (c.coordinate < 0) throw std::invalid_argument("CoordinateLimitForce " + f.name + ": no coordinate '" + name->second + "'");
    const double w = model.coordinates[static_cast<size_t>(c.coordinate)].motion_type == MotionType::kRotational ? M_PI / 180 : 1.0;
    auto get = [&](const char* key, double fallback) {
      const auto it = f.properties.find(key);
      return it == f.properties.end() ? fallback : it->second;
    };
    c.q_upper = w * get("upper_limit", 0.0);
    c.q_lower = w * get("lower_limit", 0.0);
    c.k_upper = get("upper_stiffness", 1.0) / w;
    c.k_lower = get("lower_stiffness", 1.0) / w;
    c.damping = get("damping", 0.001) / w;
    c.transition = w * get("transition", 0.1);
    out.push_back(c);
  }
  return out;
}

}  // namespace msk
