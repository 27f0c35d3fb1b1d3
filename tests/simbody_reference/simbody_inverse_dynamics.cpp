#include "simbody_reference/simbody_inverse_dynamics.hpp"

#include <Simbody.h>

#include <stdexcept>

#include "simbody_reference/simbody_system.hpp"

namespace msk {

struct SimbodyInverseDynamics::Impl {
  explicit Impl(const Model& m) : system(m), state(system.default_state()) {}
  SimbodySystem system;
  SimTK::State state;
  SimTK::Vector mobility_forces, known_udot, residual;
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
};

SimbodyInverseDynamics::SimbodyInverseDynamics(const Model& model, InverseDynamicsOptions options)
    : model_(model), impl_(std::make_unique<Impl>(model)) {
  limits_ = AppliedLimitForces(model, options);
  const int nu = impl_->state.getNU(), nb = impl_->system.matter().getNumBodies();
  impl_->mobility_forces.resize(nu);
  impl_->known_udot.resize(nu);
  impl_->residual.resize(nu);
  impl_->body_forces.resize(nb);
}

SimbodyInverseDynamics::~SimbodyInverseDynamics() = default;

void SimbodyInverseDynamics::Calc(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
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
}

}  // namespace msk
