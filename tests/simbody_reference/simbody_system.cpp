#include "simbody_reference/simbody_system.hpp"

#include <Simbody.h>

#include <stdexcept>

#include "msk/model/joint_axes.hpp"
#include "msk/model/kinematics.hpp"

namespace msk {
namespace {

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

SimTK::Transform ToTransform(const Transform& X) {
  SimTK::Mat33 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = X.linear()(r, c);
  return SimTK::Transform(SimTK::Rotation(R, true), ToVec3(X.translation()));
}

// A model function as a Simbody Function of 0 (constant axis) or 1 argument.
class AxisFunction : public SimTK::Function {
 public:
  AxisFunction(Function f, int num_args) : f_(std::move(f)), num_args_(num_args) {}
  SimTK::Real calcValue(const SimTK::Vector& x) const override { return f_.Value(num_args_ ? x[0] : 0.0); }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const override {
    if (num_args_ == 0) return 0.0;
    const double v = x[0];
    if (components.size() == 1) return f_.Derivative(v);
    if (components.size() == 2) return f_.SecondDerivative(v);
    return 0.0;
  }
  int getArgumentSize() const override { return num_args_; }
  int getMaxDerivativeOrder() const override { return 2; }

 private:
  Function f_;
  int num_args_;
};

// The coupler as a constraint function of (q_independent, q_dependent) that is zero when
// satisfied: scale·f(q_i) − q_d.
class CouplerFunction : public SimTK::Function {
 public:
  CouplerFunction(Function f, double scale) : f_(std::move(f)), scale_(scale) {}
  SimTK::Real calcValue(const SimTK::Vector& x) const override { return scale_ * f_.Value(x[0]) - x[1]; }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& c, const SimTK::Vector& x) const override {
    if (c.size() == 1) return c[0] == 0 ? scale_ * f_.Derivative(x[0]) : -1.0;
    if (c.size() == 2) return (c[0] == 0 && c[1] == 0) ? scale_ * f_.SecondDerivative(x[0]) : 0.0;
    return 0.0;
  }
  int getArgumentSize() const override { return 2; }
  int getMaxDerivativeOrder() const override { return 2; }

 private:
  Function f_;
  double scale_;
};

}  // namespace

struct SimbodySystem::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::State state;
};

SimbodySystem::SimbodySystem(const Model& model) : impl_(std::make_unique<Impl>()) {
  auto& matter = impl_->matter;
  mobod_of_body_.assign(model.bodies.size(), 0);
  state_index_.assign(model.coordinates.size(), -1);
  std::vector<std::pair<SimTK::MobilizedBodyIndex, int>> q_of(model.coordinates.size());
  std::vector<SimTK::MobilizedBody> mobods(model.bodies.size());
  mobods[0] = matter.Ground();
  const Eigen::VectorXd q_default = model.DefaultCoordinates();
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    const Body& b = model.bodies[joint.child_body];
    // OpenSim gives the inertia about the mass centre; Simbody wants it about the body origin.
    const SimTK::Vec3 com = ToVec3(b.mass_center);
    SimTK::Inertia I_c(SimTK::Mat33(b.inertia(0, 0), b.inertia(0, 1), b.inertia(0, 2), b.inertia(1, 0), b.inertia(1, 1),
                                    b.inertia(1, 2), b.inertia(2, 0), b.inertia(2, 1), b.inertia(2, 2)));
    // Simbody rejects inertia on a massless body (MoBL-ARMS' thorax: mass 0, inertia 1 1 1):
    // a massless body carries no inertia here. This matters only if that body accelerates.
    const SimTK::Inertia I_o = b.mass > 0 ? I_c.shiftFromMassCenter(com, b.mass) : SimTK::Inertia(0.0);
    const SimTK::Body::Rigid body(SimTK::MassProperties(b.mass, com, I_o));
    SimTK::MobilizedBody& parent = mobods[joint.parent_body];
    const SimTK::Transform X_PF = ToTransform(joint.X_PF), X_BM = ToTransform(joint.X_BM);
    if (joint.coordinates.empty()) {
      // Constant transforms only: X_FM does not depend on q, fold it into the weld.
      const Transform X_FM = CalcJointTransform(model, j, q_default);
      mobods[joint.child_body] = SimTK::MobilizedBody::Weld(parent, ToTransform(joint.X_PF * X_FM), body, X_BM);
    } else {
      std::vector<const SimTK::Function*> functions;
      std::vector<std::vector<int>> indices;
      const std::array<Eigen::Vector3d, 6> axes = IndependentJointAxes(joint);
      std::vector<SimTK::Vec3> simbody_axes;
      for (int k = 0; k < 6; ++k) {
        const TransformAxis& t = joint.axes[k];
        int local = -1;
        for (size_t c = 0; c < joint.coordinates.size(); ++c)
          if (joint.coordinates[c] == t.coordinate) local = static_cast<int>(c);
        if (t.coordinate >= 0 && local < 0)
          throw std::invalid_argument("joint '" + joint.name + "': an axis uses coordinate '" +
                                      model.coordinates[t.coordinate].name + "' of another joint");
        functions.push_back(new AxisFunction(t.function, local >= 0 ? 1 : 0));
        indices.push_back(local >= 0 ? std::vector<int>{local} : std::vector<int>{});
        simbody_axes.push_back(ToVec3(axes[k]));
      }
      mobods[joint.child_body] = SimTK::MobilizedBody::FunctionBased(
          parent, X_PF, body, X_BM, static_cast<int>(joint.coordinates.size()), functions, indices, simbody_axes);
    }
    mobod_of_body_[joint.child_body] = static_cast<int>(mobods[joint.child_body].getMobilizedBodyIndex());
    for (size_t c = 0; c < joint.coordinates.size(); ++c)
      q_of[joint.coordinates[c]] = {mobods[joint.child_body].getMobilizedBodyIndex(), static_cast<int>(c)};
  }
  for (const CouplerConstraint& k : model.couplers) {
    SimTK::Array_<SimTK::MobilizedBodyIndex> bodies{q_of[k.independent].first, q_of[k.dependent].first};
    SimTK::Array_<SimTK::MobilizerQIndex> qs{SimTK::MobilizerQIndex(q_of[k.independent].second),
                                             SimTK::MobilizerQIndex(q_of[k.dependent].second)};
    SimTK::Constraint::CoordinateCoupler(matter, new CouplerFunction(k.function, k.scale_factor), bodies, qs);
  }
  for (size_t i = 0; i < model.coordinates.size(); ++i) {
    const Coordinate& c = model.coordinates[i];
    if (!c.locked) continue;
    SimTK::Constraint::PrescribedMotion(matter, new SimTK::Function::Constant(c.default_value, 1),
                                        q_of[i].first, SimTK::MobilizerQIndex(q_of[i].second));
  }
  SimTK::Force::UniformGravity(impl_->forces, matter, ToVec3(model.gravity));
  impl_->state = impl_->system.realizeTopology();
  for (size_t i = 0; i < model.coordinates.size(); ++i) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(q_of[i].first);
    state_index_[i] = static_cast<int>(mb.getFirstQIndex(impl_->state)) + q_of[i].second;
  }
  SetState(impl_->state, q_default, Eigen::VectorXd());
}

SimbodySystem::~SimbodySystem() = default;

const SimTK::MultibodySystem& SimbodySystem::system() const { return impl_->system; }
const SimTK::SimbodyMatterSubsystem& SimbodySystem::matter() const { return impl_->matter; }
const SimTK::State& SimbodySystem::default_state() const { return impl_->state; }

void SimbodySystem::SetState(SimTK::State& state, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& u) const {
  if (q.size() != static_cast<Eigen::Index>(state_index_.size()) ||
      (u.size() != 0 && u.size() != static_cast<Eigen::Index>(state_index_.size())))
    throw std::invalid_argument("SimbodySystem::SetState: q has size " + std::to_string(q.size()) + " and u size " +
                                std::to_string(u.size()) + ", expected " + std::to_string(state_index_.size()));
  if (state.getSystemStage() < SimTK::Stage::Model) impl_->system.realizeModel(state);
  for (size_t i = 0; i < state_index_.size(); ++i) {
    state.updQ()[state_index_[i]] = q[static_cast<Eigen::Index>(i)];
    state.updU()[state_index_[i]] = u.size() ? u[static_cast<Eigen::Index>(i)] : 0.0;
  }
  impl_->system.realize(state, SimTK::Stage::Velocity);
}

}  // namespace msk
