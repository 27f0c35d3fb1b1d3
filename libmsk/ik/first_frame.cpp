#include "msk/ik/first_frame.hpp"

#include <limits>

namespace msk {
namespace {

// Σ w‖x − x*‖² of the marker tasks plus Σ w (q − q*)² of the coordinate tasks at q.
double WeightedCost(const Model& model, const std::vector<IkMarkerTask>& markers, const std::vector<IkCoordinateTask>& coordinates,
                    const Eigen::Ref<const Eigen::Matrix3Xd>& targets, const Eigen::VectorXd& q) {
  KinematicsWorkspace ws(model);
  CalcBodyPoses(model, ws, q);
  double cost = 0;
  for (const IkMarkerTask& t : markers) {
    if (!targets.col(t.marker).allFinite()) continue;
    const Marker& m = model.markers[static_cast<size_t>(t.marker)];
    cost += t.weight * (ws.X_GB[static_cast<size_t>(m.body)] * m.location - targets.col(t.marker)).squaredNorm();
  }
  for (const IkCoordinateTask& c : coordinates) cost += c.weight * (q[c.coordinate] - c.value) * (q[c.coordinate] - c.value);
  return cost;
}

}  // namespace

IkFrameResult SolveFirstFrame(const Model& model, const std::vector<IkMarkerTask>& markers, const std::vector<IkCoordinateTask>& coordinates,
                              const IkOptions& options, const Eigen::Ref<const Eigen::Matrix3Xd>& targets, Eigen::Ref<Eigen::VectorXd> q) {
  const Eigen::VectorXd start = q;
  MarkerIk ik(model, markers, coordinates, options);
  auto held = [&](auto keep) {  // options with every coordinate but those `keep` accepts held
    IkOptions o = options;
    for (int c = 0; c < model.num_coordinates(); ++c)
      if (!keep(c)) o.locked.push_back(c);
    return o;
  };
  auto joint_of = [&](int c) { return model.coordinates[static_cast<size_t>(c)].joint; };
  Model unclamped = model;
  for (Coordinate& c : unclamped.coordinates) c.clamped = false;

  IkFrameResult best;
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_q = start, trial;
  for (int strategy = 0; strategy < 4; ++strategy) {
    trial = start;
    if (strategy == 1) {
      MarkerIk root(model, markers, coordinates, held([&](int c) { return model.joints[static_cast<size_t>(joint_of(c))].parent_body == 0; }));
      (void)root.Solve(targets, trial);
    } else if (strategy == 2) {
      MarkerIk loose(unclamped, markers, coordinates, options);
      (void)loose.Solve(targets, trial);
    } else if (strategy == 3) {
      for (size_t jt = 0; jt < model.joints.size(); ++jt) {  // parent before child
        if (model.joints[jt].coordinates.empty()) continue;
        MarkerIk one(model, markers, coordinates, held([&](int c) { return joint_of(c) == static_cast<int>(jt); }));
        (void)one.Solve(targets, trial);
      }
    }
    const IkFrameResult r = ik.Solve(targets, trial);
    const double cost = WeightedCost(model, markers, coordinates, targets, trial);
    if (cost < best_cost) best_cost = cost, best = r, best_q = trial;
  }
  q = best_q;
  return best;
}

}  // namespace msk
