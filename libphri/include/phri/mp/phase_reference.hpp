#pragma once
/// @file
/// The phase reference of pHRIP (thesis §4.5): the demonstrations' paths time-normalised and
/// averaged, against which an observed partial movement's phase is found by DTW.

#include <Eigen/Core>
#include <vector>

#include "phri/mp/phrip.hpp"

namespace phri {

/// Each demonstration's positions resampled linearly (align/resample.hpp) to the median length
/// and averaged. Throws std::invalid_argument with no demonstrations.
Eigen::MatrixXd PhaseReference(const std::vector<PhripDemonstration>& demos);

}  // namespace phri
