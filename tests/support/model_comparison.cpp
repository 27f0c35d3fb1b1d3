#include "support/model_comparison.hpp"

#include <random>

#include "msk/model/kinematics.hpp"
#include "msk/path/moment_arm.hpp"

namespace test {

ModelGaps CompareModels(const msk::Model& a, const msk::Model& b, int poses, unsigned seed) {
  std::mt19937 rng(seed);
  msk::KinematicsWorkspace ka(a), kb(b);
  std::vector<const msk::PathDescription*> pa, pb;
  for (const msk::Muscle& m : a.muscles) {
    const int k = b.FindMuscle(m.name);
    if (k < 0) continue;
    pa.push_back(&m.path);
    pb.push_back(&b.muscles[static_cast<size_t>(k)].path);
  }
  msk::PathWorkspace wa(a), wb(b);
  Eigen::VectorXd La(static_cast<Eigen::Index>(pa.size())), Lb(static_cast<Eigen::Index>(pb.size()));
  ModelGaps g;
  for (int trial = 0; trial < poses; ++trial) {
    Eigen::VectorXd q = a.DefaultCoordinates();
    for (int i = 0; i < a.num_coordinates(); ++i) {
      const msk::Coordinate& c = a.coordinates[static_cast<size_t>(i)];
      if (!c.locked && c.coupler < 0 && c.range_max > c.range_min) q[i] = std::uniform_real_distribution<double>(c.range_min, c.range_max)(rng);
    }
    msk::ApplyCouplers(a, q);
    msk::CalcBodyPoses(a, ka, q);
    msk::CalcBodyPoses(b, kb, q);
    for (size_t k = 0; k < ka.X_GB.size() && k < kb.X_GB.size(); ++k) g.body = std::max(g.body, (ka.X_GB[k].matrix() - kb.X_GB[k].matrix()).cwiseAbs().maxCoeff());
    for (const msk::Marker& m : a.markers) {
      const int k = b.FindMarker(m.name);
      if (k < 0) continue;
      const msk::Marker& n = b.markers[static_cast<size_t>(k)];
      g.marker = std::max(g.marker, (ka.X_GB[static_cast<size_t>(m.body)] * m.location - kb.X_GB[static_cast<size_t>(n.body)] * n.location).norm());
    }
    msk::CalcPathLengths(a, pa, q, wa, La);
    msk::CalcPathLengths(b, pb, q, wb, Lb);
    if (La.size() > 0) g.length = std::max(g.length, (La - Lb).cwiseAbs().maxCoeff());
  }
  return g;
}

}  // namespace test
