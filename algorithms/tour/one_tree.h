// Held-Karp 1-tree lower bound by subgradient optimisation (Held & Karp 1970, 1971; step rule
// of Held, Wolfe & Crowder 1974 with the direction smoothing of Volgenant & Jonker 1982).
//
// A 1-tree on n nodes with a special node s is a spanning tree on the other n - 1 nodes plus
// the two cheapest edges at s; every tour is a 1-tree, so the cheapest 1-tree under the
// costs d(i, j) + pi_i + pi_j, minus 2 * sum(pi), is a lower bound on the optimal tour for
// any node penalties pi. The subgradient ascent moves pi along (degree - 2) to raise it; the
// best value over the iterations is reported, so the result is a valid bound whatever the
// step rule does. Dense Prim, O(n^2) per iteration, no allocation inside the loop; fully
// deterministic (no randomness, ties broken by the lower index).
//
// Edge constraints (forced / forbidden edges) make the same bound valid for the
// subproblems of a branch and bound (branch_bound.h): the 1-tree then takes every forced
// edge and avoids forbidden ones; if it cannot, the subproblem has no tour.
#pragma once

#include <limits>
#include <utility>
#include <vector>

#include "algorithms/core/timer.h"
#include "algorithms/tour/instance.h"

namespace castbench::tour {

// Branching constraints on the edges of an n-node instance: a symmetric n x n table.
// The caller keeps it consistent (forced edges form vertex-disjoint paths, at most two at
// a node); the 1-tree relies on that to contain every forced edge.
struct EdgeConstraints {
  enum State : signed char { kFree = 0, kForced = 1, kForbidden = 2 };

  EdgeConstraints() = default;
  explicit EdgeConstraints(int nodes)
      : n(nodes), state(static_cast<std::size_t>(nodes) * static_cast<std::size_t>(nodes), kFree) {}
  signed char operator()(int i, int j) const { return state[static_cast<std::size_t>(i) * n + j]; }
  void Set(int i, int j, State s) {
    state[static_cast<std::size_t>(i) * n + j] = s;
    state[static_cast<std::size_t>(j) * n + i] = s;
  }

  int n = 0;
  std::vector<signed char> state;
};

struct OneTreeBoundResult {
  double bound = 0;        // best lower bound over the iterations (the tour length if is_tour)
  std::vector<double> pi;  // the penalties that gave `bound`
  bool is_tour = false;    // the best 1-tree is a tour: `bound` is then optimal (for the
                           // constrained subproblem) and `tour` is that tour
  std::vector<int> tour;   // when is_tour: the tour, starting at node 0
  bool feasible = true;    // false: the constraints leave no tour (bound is +infinity)
  bool timed_out = false;  // the deadline stopped the ascent
  int iterations = 0;      // 1-trees computed
  // The 1-tree at `pi` (n edges, i < j in each pair) and the node degrees in it.
  std::vector<std::pair<int, int>> edges;
  std::vector<int> degree;
};

struct HeldKarpOptions {
  int max_iterations = 1000;
  // Target of the Polyak step t = lambda (upper_bound - best bound so far) / |d|^2, d the
  // smoothed subgradient: a tour length (or any value above the bound). <= 0: the
  // nearest-neighbour tour length is used.
  double upper_bound = 0;
  double initial_lambda = 2.0;
  // Lambda is halved after this many iterations without a new best bound; <= 0: automatic
  // (from max_iterations and n). The ascent stops when lambda falls below min_lambda.
  int lambda_period = 0;
  double min_lambda = 1e-5;
  // Stop as soon as the bound exceeds this value (a branch and bound prunes there).
  double stop_above = std::numeric_limits<double>::infinity();
  int special = 0;  // the special node of the 1-tree
  const Deadline* deadline = nullptr;
};

// One 1-tree under penalties `pi` (size n, may be null for zero) and optional constraints.
// Returns L(pi) = cost of the 1-tree under d + pi_i + pi_j, minus 2 sum(pi); fills
// edges/degree of `out` and sets out->feasible = false when a forbidden edge was unavoidable.
// n >= 3.
double ComputeOneTree(const Instance& inst, const double* pi, int special,
                      const EdgeConstraints* constraints, OneTreeBoundResult* out);

// Held-Karp bound by subgradient ascent from `initial_pi` (empty: zero) under optional
// constraints. Valid for every n: n = 1 gives 0, n = 2 gives 2 d(0, 1) (both as tours).
OneTreeBoundResult HeldKarpBound(const Instance& inst, const HeldKarpOptions& options,
                                 const std::vector<double>& initial_pi = {},
                                 const EdgeConstraints* constraints = nullptr);

// Lower bound on the optimal closed tour of `inst`: the unconstrained bound above with
// `max_iterations` 1-trees; upper_bound (if > 0, e.g. a known tour length) drives the step.
// n = 1000 with 1000 iterations takes about a second.
OneTreeBoundResult HeldKarpBound(const Instance& inst, double upper_bound, int max_iterations,
                                 const Deadline* deadline = nullptr);

}  // namespace castbench::tour
