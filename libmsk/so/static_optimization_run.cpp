#include "msk/so/static_optimization_run.hpp"

#include <stdexcept>

#include "msk/id/inverse_dynamics_run.hpp"

namespace msk {

const std::vector<std::string>& SoStatusLabels() {
  static const std::vector<std::string> labels = {"converged", "iterations", "constraint_residual", "reserve_max", "constrained_coordinates", "ipopt"};
  return labels;
}

SoTrajectory RunStaticOptimization(StaticOptimizer& so, const SmoothedCoordinates& sm, const Eigen::Ref<const Eigen::MatrixXd>& tau,
                                   const std::vector<int>& frames, const SoRunOptions& options) {
  const int nf = static_cast<int>(frames.size()), na = so.num_actuators();
  if (tau.rows() != nf) throw std::invalid_argument("RunStaticOptimization: one row of generalized forces per frame");
  SoTrajectory out;
  out.time.resize(nf);
  out.activation.resize(nf, na);
  out.force.resize(nf, na);
  out.status.resize(nf, static_cast<Eigen::Index>(SoStatusLabels().size()));
  const Eigen::VectorXd none = Eigen::VectorXd::Constant(na, std::nan(""));
  SoFrameResult r;
  for (int f = 0; f < nf; ++f) {
    const int k = frames[static_cast<size_t>(f)];
    const double t = sm.t[k];
    so.Solve(sm.q.row(k).transpose(), sm.u.row(k).transpose(), tau.row(f).transpose(), options.held ? options.held->At(t) : none, r);
    out.time[f] = t;
    out.activation.row(f) = r.activation.transpose();
    out.force.row(f) = r.force.transpose();
    out.status.row(f) << (r.converged ? 1.0 : 0.0), r.iterations, r.residual, r.reserve_torque, r.constrained,
        std::string(r.solver) == "ipopt" ? 1.0 : 0.0;
    out.failed += !r.converged;
    if (options.on_frame) options.on_frame(f, k, r);
  }
  return out;
}

SoTrajectory RunMotionStaticOptimization(const Model& model, const SmoothedCoordinates& motion, const ExternalLoadSet& loads,
                                         const std::vector<int>& frames, const StaticOptimizationOptions& options,
                                         const InverseDynamicsOptions& id_options, const Table* held, const std::string& held_name,
                                         const std::function<void(int, int, const SoFrameResult&)>& on_frame, std::vector<std::string>* actuators) {
  StaticOptimizer so(model, options);
  const HeldActivations fixed = held ? HeldActivations(*held, so.actuator_names(), held_name) : HeldActivations();
  if (actuators) *actuators = so.actuator_names();
  InverseDynamics id(model, id_options);
  const Eigen::MatrixXd tau = RunInverseDynamics(id, motion, loads, frames);  // the solved frames only
  SoRunOptions run;
  run.held = &fixed;
  run.on_frame = on_frame;
  return RunStaticOptimization(so, motion, tau, frames, run);
}

}  // namespace msk
