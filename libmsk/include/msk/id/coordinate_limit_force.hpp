#pragma once
/// @file
/// The model's CoordinateLimitForces that apply force (model/coordinate_limit_force.hpp holds
/// the force law; io/osim_file.cpp reads them).

#include <vector>

#include "msk/model/model.hpp"

namespace msk {

std::vector<CoordinateLimitForce> CoordinateLimitForcesOf(const Model& model);

}  // namespace msk
