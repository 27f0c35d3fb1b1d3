#pragma once
// Two models with the same coordinates compared where it matters: body poses, markers (by
// name) and muscle-tendon lengths (by name, OpenSim's convention) at random poses.

#include "msk/model/model.hpp"

namespace test {

struct ModelGaps {
  double body = 0;    ///< largest difference of a body pose's entries (rotation and origin, m)
  double marker = 0;  ///< m, markers present in both
  double length = 0;  ///< m, muscles present in both
};

/// Over `poses` poses of `a` drawn inside every free coordinate's range (seed `seed`), couplers applied.
ModelGaps CompareModels(const msk::Model& a, const msk::Model& b, int poses, unsigned seed);

}  // namespace test
