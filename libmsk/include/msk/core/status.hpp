#pragma once
/// @file
/// Per-frame outcome of a numerical solve (IK, SO, equilibrium). Numerical failure is data,
/// not an exception, so that one bad frame never aborts a trial (docs/style.md §5).

#include <string>

namespace msk {

enum class Status { kOk, kIterationLimit, kInfeasible, kNotConverged, kInvalidInput };

/// "ok", "iteration_limit", "infeasible", "not_converged", "invalid_input".
const char* to_string(Status status);

}  // namespace msk
