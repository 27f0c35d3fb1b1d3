#include "msk/id/coordinate_limit_force.hpp"

namespace msk {

std::vector<CoordinateLimitForce> CoordinateLimitForcesOf(const Model& model) {
  std::vector<CoordinateLimitForce> out;
  for (const CoordinateLimitForce& f : model.coordinate_limit_forces)
    if (f.applies_force) out.push_back(f);
  return out;
}

}  // namespace msk
