#include "msk/id/inverse_dynamics.hpp"

#include <algorithm>
#include <Simbody.h>

#include <stdexcept>

namespace msk {

std::vector<std::string> ForcesNotApplied(const Model& model, const std::vector<std::string>& excluded, bool muscles_excluded) {
  auto is_excluded = [&](const std::string& name) { return std::find(excluded.begin(), excluded.end(), name) != excluded.end(); };
  std::vector<std::string> lines;
  for (const char* type : {"Ligament", "PathSpring", "PointToPointSpring", "BushingForce"}) {
    int count = 0;
    std::string names;
    for (const OtherForce& f : model.other_forces) {
      const auto on = f.properties.find("appliesForce"), off = f.properties.find("isDisabled");
      const bool applies = (on == f.properties.end() || on->second != 0) && (off == f.properties.end() || off->second == 0);
      if (f.type == type && applies && !is_excluded(f.name)) names += (count++ ? ", " : "") + f.name;
    }
    if (count > 0)
      lines.push_back(std::to_string(count) + " " + type + " force(s) in the model are not applied (" + names +
                      "); they matter only where they are stretched or displaced from rest");
  }
  if (!muscles_excluded) {
    int count = 0;
    for (const Muscle& m : model.muscles) count += m.applies_force && !is_excluded(m.name);
    if (count > 0)
      lines.push_back(std::to_string(count) + " muscle(s) are not applied in inverse dynamics (OpenSim applies them at their default state "
                      "unless forces_to_exclude lists Muscles, as its example setups do)");
  }
  return lines;
}

struct InverseDynamics::Impl {
  explicit Impl(const Model& m) : system(m), state(system.default_state()) {}
  SimbodySystem system;
  SimTK::State state;
  SimTK::Vector mobility_forces, known_udot, residual;
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
};

InverseDynamics::InverseDynamics(const Model& model, InverseDynamicsOptions options)
    : model_(model), impl_(std::make_unique<Impl>(model)), ws_(model) {
  if (options.coordinate_limit_forces) limits_ = CoordinateLimitForcesOf(model);
  limits_.erase(std::remove_if(limits_.begin(), limits_.end(),
                               [&](const CoordinateLimitForce& c) {
                                 return std::find(options.excluded_forces.begin(), options.excluded_forces.end(), c.name) != options.excluded_forces.end();
                               }),
                limits_.end());
  const int nu = impl_->state.getNU(), nb = impl_->system.matter().getNumBodies();
  impl_->mobility_forces.resize(nu);
  impl_->known_udot.resize(nu);
  impl_->residual.resize(nu);
  impl_->body_forces.resize(nb);
}

InverseDynamics::~InverseDynamics() = default;

void InverseDynamics::UpdateKinematics(const Eigen::Ref<const Eigen::VectorXd>& q) { CalcBodyPoses(model_, ws_, q); }

void InverseDynamics::Calc(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& udot, const std::vector<AppliedLoad>& loads,
                           Eigen::Ref<Eigen::VectorXd> tau) {
  const int nq = model_.num_coordinates();
  if (q.size() != nq || u.size() != nq || udot.size() != nq || tau.size() != nq)
    throw std::invalid_argument("inverse dynamics: q, u, udot and tau need " + std::to_string(nq) + " entries");
  Impl& s = *impl_;
  const SimTK::SimbodyMatterSubsystem& matter = s.system.matter();
  s.system.SetState(s.state, q, u);
  s.mobility_forces = 0;
  s.known_udot = 0;
  s.body_forces = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int i = 0; i < nq; ++i) s.known_udot[s.system.state_index(i)] = udot[i];
  // Gravity on every body, at its mass centre: Simbody body forces are (moment about the body
  // origin, force), both in ground.
  const Eigen::Vector3d& g = model_.gravity;
  const SimTK::Vec3 gv(g.x(), g.y(), g.z());
  for (int b = 1; b < model_.num_bodies(); ++b) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(s.system.mobilized_body(b)));
    const double m = mb.getBodyMass(s.state);
    if (m == 0) continue;
    const SimTK::Vec3 com_G = mb.getBodyRotation(s.state) * mb.getBodyMassCenterStation(s.state);
    s.body_forces[mb.getMobilizedBodyIndex()] += SimTK::SpatialVec(com_G % (m * gv), m * gv);
  }
  // External loads, each at its point of application.
  for (const AppliedLoad& l : loads) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(s.system.mobilized_body(l.body)));
    const SimTK::Vec3 origin = mb.getBodyOriginLocation(s.state);
    const SimTK::Vec3 f(l.force.x(), l.force.y(), l.force.z()), p(l.point.x(), l.point.y(), l.point.z());
    const SimTK::Vec3 t(l.torque.x(), l.torque.y(), l.torque.z());
    s.body_forces[mb.getMobilizedBodyIndex()] += SimTK::SpatialVec((p - origin) % f + t, f);
  }
  for (const CoordinateLimitForce& c : limits_)
    s.mobility_forces[s.system.state_index(c.coordinate)] += c.Force(q[c.coordinate], u[c.coordinate]);
  matter.calcResidualForceIgnoringConstraints(s.state, s.mobility_forces, s.body_forces, s.known_udot, s.residual);
  for (int i = 0; i < nq; ++i) tau[i] = s.residual[s.system.state_index(i)];
  CalcBodyPoses(model_, ws_, q);
}

std::string GeneralizedForceLabel(const Model& model, int c) {
  const Coordinate& co = model.coordinates[static_cast<size_t>(c)];
  return co.name + (co.motion_type == MotionType::kRotational ? "_moment" : "_force");
}

}  // namespace msk
