// SolveIkFromStarts: a frame with no previous solution, only a guess (the default pose).
// A participant standing far from it (turned, displaced, arms raised) can pull a solve from
// there into a minimum with limbs at their limits, where OpenSim's assembler, from the same
// pose, finds a better one. So several starts are solved to convergence and the lowest cost is
// kept: the guess itself; the joints on ground first, the rest held; every coordinate unclamped
// first; each joint alone, outward from ground, first. Measured on Rajagopal's walking trial,
// frame 0: weighted cost 0.1451 m² from the default pose alone, 0.1401 m² kept here (OpenSim
// 0.1409 m²); the first start alone left the left arm at its rotation limit.

#include "msk/ik/marker_ik.hpp"

namespace msk {

IkFrameResult SolveIkFromStarts(const IkProblem& problem, IkWorkspace& ws, const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                                Eigen::Ref<Eigen::VectorXd> q) {
  const Model& model = problem.model();
  const Eigen::VectorXd guess = q;
  // A start's problem: these tasks (at this frame's coordinate values) with `options`.
  std::vector<IkCoordinateTask> coords = problem.coordinate_tasks();
  for (size_t k = 0; k < coords.size(); ++k) coords[k].value = ws.coordinate_values[k];
  auto solve_with = [&](const IkOptions& options, Eigen::VectorXd& x) {
    const IkProblem start(model, problem.marker_tasks(), coords, options);
    IkWorkspace start_ws(start);
    (void)SolveIk(start, start_ws, targets, x);
  };
  auto held = [&](auto keep) {  // these options with every coordinate `keep` refuses held too
    IkOptions o = problem.options();
    for (int c = 0; c < model.num_coordinates(); ++c)
      if (!keep(c)) o.locked.push_back(c);
    return o;
  };
  auto joint_of = [&](int c) { return model.coordinates[static_cast<size_t>(c)].joint; };
  IkOptions unclamped = problem.options();
  unclamped.clamp = false;

  IkFrameResult best;
  Eigen::VectorXd best_q = guess, trial;
  for (int start = 0; start < 4; ++start) {
    trial = guess;
    if (start == 1) {
      solve_with(held([&](int c) { return model.joints[static_cast<size_t>(joint_of(c))].parent_body == 0; }), trial);
    } else if (start == 2) {
      solve_with(unclamped, trial);
    } else if (start == 3) {
      for (size_t jt = 0; jt < model.joints.size(); ++jt) {  // parent before child
        if (model.joints[jt].coordinates.empty()) continue;
        solve_with(held([&](int c) { return joint_of(c) == static_cast<int>(jt); }), trial);
      }
    }
    const IkFrameResult r = SolveIk(problem, ws, targets, trial);
    if (start == 0 || r.cost < best.cost) best = r, best_q = trial;
  }
  q = best_q;
  return best;
}

}  // namespace msk
