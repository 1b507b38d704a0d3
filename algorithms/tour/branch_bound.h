// Branch and bound on Held-Karp 1-tree bounds (Held & Karp 1971; branching rule of
// Volgenant & Jonker 1982): exact, time-limited.
//
// Every search node is a set of forced and forbidden edges. Its bound is the Held-Karp
// 1-tree bound under those constraints (one_tree.h), by subgradient ascent warm-started
// from the parent's penalties. A node whose best 1-tree is a tour is solved; otherwise the
// search branches on a node i of degree > 2 in the 1-tree (the one at the free tree edge
// of largest cost under the penalties) and its two costliest free tree edges e1, e2, into
// the partition {e1 forbidden}, {e1 forced, e2 forbidden}, {e1, e2 forced, the
// other edges at i forbidden} (two children when i already has a forced edge). Forcing
// propagates: a node with two forced edges loses its other edges, an edge that would close
// a subtour is forbidden, a node left with two allowed edges gets them forced. The search is
// depth first, the child with the lowest bound first; a node is pruned when
// ceil(bound) >= best tour (integral instances) or bound >= best * (1 - 1e-12).
// The first tour comes from nearest neighbour + 2-opt + Or-opt (several starts), improved
// by a fixed number of double-bridge kicks drawn from Rng(options.seed).
//
// Open paths are solved as closed tours of ReduceOpenPathToTour with the edge dummy-start
// forced. On the time limit the best tour is returned with Termination::kTimeLimit and
// summary.lower_bound = the least bound of the open search nodes (a proven bound).
// summary.iterations = search nodes whose bound was computed (the root included).
// Proves the TSPLIB instances of 26-76 nodes optimal in well under a second, most of
// 100-120 nodes in seconds (pr76 and pr107 not within 30 s). Limitation: on non-integral
// instances with many ties (collinear or coincident points) the bound approaches the optimum
// without reaching it within 1e-12, and the proof may not finish in the time limit.
#pragma once

#include "algorithms/tour/solver.h"

namespace castbench::tour {

class BranchBound : public Solver {
 public:
  Result Solve(const Problem& problem, const Options& options) const override;
};

}  // namespace castbench::tour
