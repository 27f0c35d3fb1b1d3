// MarkerIk::SolveFromStarts: a frame with no previous solution, only a guess (the default pose).
// A participant standing far from it (turned, displaced, arms raised) can pull a solve from
// there into a minimum with limbs at their limits, where OpenSim's assembler, from the same
// pose, finds a better one. So several starts are solved to convergence and the lowest cost is
// kept: the guess itself; the joints on ground first, the rest held; every coordinate unclamped
// first; each joint alone, outward from ground, first. Measured on Rajagopal's walking trial,
// frame 0: weighted cost 0.1451 m² from the default pose alone, 0.1401 m² kept here (OpenSim
// 0.1409 m²); the first start alone left the left arm at its rotation limit.

#include "msk/ik/marker_ik.hpp"

namespace msk {

IkFrameResult MarkerIk::SolveFromStarts(const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q) {
  const Eigen::VectorXd guess = q;
  auto held = [&](auto keep) {  // these options with every coordinate `keep` refuses held too
    IkOptions o = options_;
    for (int c = 0; c < model_.num_coordinates(); ++c)
      if (!keep(c)) o.locked.push_back(c);
    return o;
  };
  auto joint_of = [&](int c) { return model_.coordinates[static_cast<size_t>(c)].joint; };
  Model unclamped = model_;
  for (Coordinate& c : unclamped.coordinates) c.clamped = false;

  IkFrameResult best;
  Eigen::VectorXd best_q = guess, trial;
  for (int start = 0; start < 4; ++start) {
    trial = guess;
    if (start == 1) {
      MarkerIk root(model_, markers_, coords_, held([&](int c) { return model_.joints[static_cast<size_t>(joint_of(c))].parent_body == 0; }));
      (void)root.Solve(targets, trial);
    } else if (start == 2) {
      MarkerIk loose(unclamped, markers_, coords_, options_);
      (void)loose.Solve(targets, trial);
    } else if (start == 3) {
      for (size_t jt = 0; jt < model_.joints.size(); ++jt) {  // parent before child
        if (model_.joints[jt].coordinates.empty()) continue;
        MarkerIk one(model_, markers_, coords_, held([&](int c) { return joint_of(c) == static_cast<int>(jt); }));
        (void)one.Solve(targets, trial);
      }
    }
    const IkFrameResult r = Solve(targets, trial);
    if (start == 0 || r.cost < best.cost) best = r, best_q = trial;
  }
  q = best_q;
  return best;
}

}  // namespace msk
