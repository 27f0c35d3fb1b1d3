#include "support/random_pose.hpp"

#include <algorithm>

namespace test {

const char* const kPathModels[4] = {"models/arm26/arm26.osim", "models/mobl_arms/MOBL_ARMS_41.osim",
                                    "tests/reference/opensim-models/gait10dof18musc/subject01.osim",
                                    "tests/reference/opensim-models/rajagopal2016/Rajagopal2016.osim"};

Eigen::VectorXd RandomPose(const msk::Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q = model.DefaultCoordinates();
  for (int i = 0; i < model.num_coordinates(); ++i) {
    const msk::Coordinate& c = model.coordinates[static_cast<size_t>(i)];
    const double lo = std::max(c.range_min, -3.0), hi = std::min(c.range_max, 3.0);
    q[i] = lo + (hi - lo) * unit(rng);
  }
  msk::ApplyCouplers(model, q);
  return q;
}

}  // namespace test
