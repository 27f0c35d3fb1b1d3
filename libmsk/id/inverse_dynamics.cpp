#include "msk/id/inverse_dynamics.hpp"

#include <algorithm>
#include <stdexcept>

namespace msk {

std::vector<std::string> ForcesNotApplied(const Model& model, const std::vector<std::string>& excluded, bool muscles_excluded) {
  auto is_excluded = [&](const std::string& name) { return std::find(excluded.begin(), excluded.end(), name) != excluded.end(); };
  std::vector<std::string> lines;
  for (const PassiveForceType type :
       {PassiveForceType::kLigament, PassiveForceType::kPathSpring, PassiveForceType::kPointToPointSpring, PassiveForceType::kBushingForce}) {
    int count = 0;
    std::string names;
    for (const OtherForce& f : model.other_forces)
      if (f.type == type && f.applies_force && !is_excluded(f.name)) names += (count++ ? ", " : "") + f.name;
    if (count > 0)
      lines.push_back(std::to_string(count) + " " + to_string(type) + " force(s) in the model are not applied (" + names +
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

std::vector<CoordinateLimitForce> AppliedLimitForces(const Model& model, const InverseDynamicsOptions& options) {
  std::vector<CoordinateLimitForce> limits;
  if (options.coordinate_limit_forces) limits = CoordinateLimitForcesOf(model);
  limits.erase(std::remove_if(limits.begin(), limits.end(),
                              [&](const CoordinateLimitForce& c) {
                                return std::find(options.excluded_forces.begin(), options.excluded_forces.end(), c.name) != options.excluded_forces.end();
                              }),
               limits.end());
  return limits;
}

InverseDynamics::InverseDynamics(const Model& model, InverseDynamicsOptions options)
    : model_(model), ws_(model), limits_(AppliedLimitForces(model, options)) {
  newton_euler_.exact_coupled_rotations = options.exact_coupled_rotations;
}

void InverseDynamics::UpdateKinematics(const Eigen::Ref<const Eigen::VectorXd>& q) { CalcBodyPoses(model_, ws_.kinematics, q); }

void InverseDynamics::Calc(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
                           const Eigen::Ref<const Eigen::VectorXd>& udot, const std::vector<AppliedLoad>& loads,
                           Eigen::Ref<Eigen::VectorXd> tau) {
  CalcNewtonEulerInverseDynamics(model_, ws_, q, u, udot, loads, limits_, tau, newton_euler_);
}

std::string GeneralizedForceLabel(const Model& model, int c) {
  const Coordinate& co = model.coordinates[static_cast<size_t>(c)];
  return co.name + (co.motion_type == MotionType::kRotational ? "_moment" : "_force");
}

}  // namespace msk
