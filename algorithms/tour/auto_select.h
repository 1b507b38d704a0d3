// `auto`, the default: exact when the instance is small enough, the heuristic otherwise.
//   n <= kHeldKarpMax          held_karp (a table of at most 4 MB, milliseconds)
//   n <= kBranchBoundMax       branch_bound under the time limit; if the limit cuts it short,
//                              the better of its tour and local_search's, with its bound
//   otherwise                  local_search under the time limit
// The summary names the method that ran and whether the answer is proven optimal.
#pragma once

#include "algorithms/tour/solver.h"

namespace castbench::tour {

class AutoSelect : public Solver {
 public:
  static constexpr int kHeldKarpMax = 16;
  static constexpr int kBranchBoundMax = 60;
  Result Solve(const Problem& problem, const Options& options) const override;
};

}  // namespace castbench::tour
