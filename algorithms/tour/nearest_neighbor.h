// Nearest-neighbour construction: from the start, always move to the closest unvisited node.
// O(n^2). A baseline and the classic start for local search (Rosenkrantz, Stearns & Lewis 1977).
#pragma once

#include "algorithms/tour/solver.h"

namespace castbench::tour {

// The nearest-neighbour order from `start` (ties broken by the lower index).
std::vector<int> NearestNeighbourOrder(const Instance& inst, int start);

class NearestNeighbor : public Solver {
 public:
  Result Solve(const Problem& problem, const Options& options) const override;
};

}  // namespace castbench::tour
