#pragma once
// Random poses for the path tests, and the four models with muscle paths they run on.

#include <Eigen/Core>
#include <random>

#include "msk/model/kinematics.hpp"
#include "msk/model/model.hpp"

namespace test {

/// arm26, MoBL-ARMS 4.1, gait10dof18musc and Rajagopal 2016 (project-relative paths).
extern const char* const kPathModels[4];

/// Every coordinate uniform in its range (clipped to ±3), couplers applied.
Eigen::VectorXd RandomPose(const msk::Model& model, std::mt19937& rng);

}  // namespace test
