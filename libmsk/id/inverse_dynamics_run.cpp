#include "msk/id/inverse_dynamics_run.hpp"

#include <algorithm>
#include <vector>

namespace msk {

Eigen::MatrixXd RunInverseDynamics(InverseDynamics& id, const SmoothedCoordinates& sm, const ExternalLoadSet& loads, const std::vector<int>& frames,
                                   const InverseDynamicsRunOptions& options) {
  const int n = static_cast<int>(frames.size());
  const Eigen::Index nc = sm.q.cols();
  Eigen::MatrixXd tau_all(n, nc);
  std::vector<AppliedLoad> applied;
  Eigen::VectorXd q(nc), u(nc), a(nc), tau(nc);
  for (int f = 0; f < n; ++f) {
    const int k = frames[static_cast<size_t>(f)];
    q = sm.q.row(k).transpose();
    u = sm.u.row(k).transpose();
    a = sm.udot.row(k).transpose();
    // The loads need the body poses at q (loads expressed in a body's frame).
    id.UpdateKinematics(q);
    if (!loads.empty()) {
      const double t = options.hold_loads_at_ends ? std::clamp(sm.t[k], loads.start(), loads.end()) : sm.t[k];
      loads.At(t, id.kinematics(), applied);
    }
    id.Calc(q, u, a, applied, tau);
    tau_all.row(f) = tau.transpose();
    if (options.progress) options.progress(f + 1);
  }
  return tau_all;
}

}  // namespace msk
