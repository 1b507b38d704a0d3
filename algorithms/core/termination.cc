#include "algorithms/core/termination.h"

namespace castbench {

std::string_view ToString(Termination t) {
  switch (t) {
    case Termination::kNotRun:
      return "not_run";
    case Termination::kConverged:
      return "converged";
    case Termination::kOptimal:
      return "optimal";
    case Termination::kFeasible:
      return "feasible";
    case Termination::kMaxIterations:
      return "max_iterations";
    case Termination::kTimeLimit:
      return "time_limit";
    case Termination::kRefused:
      return "refused";
    case Termination::kDegenerate:
      return "degenerate";
    case Termination::kInvalidInput:
      return "invalid_input";
    case Termination::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace castbench
