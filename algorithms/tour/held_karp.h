// Held-Karp dynamic programming (Bellman 1962; Held & Karp 1962): exact, O(2^m m^2) time and
// O(2^m m) memory for m = n - 1 nodes after the fixed start. The table needs
// 2^m * m * 8 bytes (m = 20: 168 MB; m = 25: 6.7 GB): the solver states that figure and
// refuses before allocating when it exceeds Options::memory_limit_mb.
#pragma once

#include "algorithms/tour/solver.h"

namespace castbench::tour {

// Bytes of the DP table for a problem of n nodes.
double HeldKarpTableBytes(int n);

class HeldKarp : public Solver {
 public:
  Result Solve(const Problem& problem, const Options& options) const override;
};

}  // namespace castbench::tour
