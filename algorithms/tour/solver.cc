#include "algorithms/tour/solver.h"

#include <cmath>

namespace castbench::tour {

bool Options::IsValid(std::string* why) const {
  if (!std::isfinite(time_limit)) {
    *why = "time_limit must be finite";
    return false;
  }
  if (enumerate_max_nodes < 1) {
    *why = "enumerate_max_nodes must be positive";
    return false;
  }
  if (!(memory_limit_mb > 0)) {
    *why = "memory_limit_mb must be positive";
    return false;
  }
  return true;
}

bool CheckInput(const Problem& problem, const Options& options, const char* method,
                Result* failed) {
  std::string why;
  if (!problem.IsValid(&why) || !options.IsValid(&why)) {
    *failed = Result{};
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = why;
    failed->summary.method = method;
    return false;
  }
  return true;
}

}  // namespace castbench::tour
