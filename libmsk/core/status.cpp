#include "msk/core/status.hpp"

namespace msk {

const char* to_string(Status status) {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kIterationLimit: return "iteration_limit";
    case Status::kInfeasible: return "infeasible";
    case Status::kNotConverged: return "not_converged";
    case Status::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

}  // namespace msk
