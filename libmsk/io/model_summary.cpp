#include "msk/io/model_summary.hpp"

#include <cmath>
#include <sstream>

#include "msk/io/coordinate_table.hpp"

namespace msk {
namespace {

// Rotations in degrees, translations in metres, as OpenSim's own displays give them.
const char* Unit(const Model& m, int c) { return IsStoredInDegrees(m, c) ? "deg" : m.coordinates[static_cast<size_t>(c)].motion_type == MotionType::kTranslational ? "m" : ""; }
double Shown(const Model& m, int c, double v) { return IsStoredInDegrees(m, c) ? v * 180 / M_PI : v; }

}  // namespace

std::string FormatModelSummary(const Model& m, const std::string& source) {
  std::ostringstream o;
  o << "model " << m.name << " (" << source << ")\n";
  o << m.num_bodies() - 1 << " bodies, " << m.joints.size() << " joints, " << m.num_coordinates() << " coordinates, " << m.muscles.size()
    << " muscles, " << m.markers.size() << " markers, " << m.wrap_objects.size() << " wrap surfaces\n\ncoordinates (name, joint, motion type, range, default, state):\n";
  for (int c = 0; c < m.num_coordinates(); ++c) {
    const Coordinate& q = m.coordinates[static_cast<size_t>(c)];
    o << "  " << q.name << "  " << m.joints[static_cast<size_t>(q.joint)].name << "  " << to_string(q.motion_type) << "  [" << Shown(m, c, q.range_min)
      << ", " << Shown(m, c, q.range_max) << "] " << Unit(m, c) << "  default " << Shown(m, c, q.default_value) << (q.locked ? "  locked" : "")
      << (q.clamped ? "  clamped" : "") << (q.coupler >= 0 ? "  coupled to " + m.coordinates[static_cast<size_t>(m.couplers[static_cast<size_t>(q.coupler)].independent)].name : "")
      << "\n";
  }
  o << "\nbodies (name, mass kg, mass centre m):\n";
  for (size_t b = 1; b < m.bodies.size(); ++b) o << "  " << m.bodies[b].name << "  " << m.bodies[b].mass << "  " << m.bodies[b].mass_center.transpose() << "\n";
  o << "\nmuscles (name, model, max isometric force N, optimal fibre m, tendon slack m):\n";
  for (const Muscle& mu : m.muscles)
    o << "  " << mu.name << "  " << to_string(mu.model) << "  " << mu.max_isometric_force << "  " << mu.optimal_fiber_length << "  " << mu.tendon_slack_length << "\n";
  o << "\nmarkers (name, body, fixed):\n";
  for (const Marker& k : m.markers) o << "  " << k.name << "  " << m.bodies[static_cast<size_t>(k.body)].name << (k.fixed ? "  fixed" : "") << "\n";
  o << "\nskipped when reading:" << (m.warnings.empty() ? " nothing" : "") << "\n";
  for (const std::string& w : m.warnings) o << "  " << w << "\n";
  return o.str();
}

}  // namespace msk
