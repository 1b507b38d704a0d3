// Local search for the symmetric TSP: 2-opt and Or-opt (Croes 1958; Or 1976) restricted to
// K-nearest-neighbour candidate lists with don't-look bits and a queue of active nodes
// (Bentley 1992, "Fast algorithms for geometric travelling salesman problems"), on an array
// tour with a position array, reversing the shorter side of every 2-opt move. On top of the
// descent, an iterated local search (Lourenco, Martin & Stuetzle 2003): a localised
// double-bridge kick (two short adjacent tour segments swapped, Martin, Otto & Felten 1991),
// re-optimisation from the kicked nodes only, and a "not worse" acceptance; the best tour is
// kept.
//
// Determinism: every random choice comes from one Rng seeded with the seed, so the same
// instance, tour, seed and max_kicks give the same result. A time limit makes the number of
// kicks (and hence the result) depend on the machine's speed; set time_limit <= 0 and a
// max_kicks for fully reproducible runs (tests).
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/tour/solver.h"

namespace castbench::tour {

struct LocalSearchParams {
  bool perturb = true;      // false: the 2-opt + Or-opt descent only
  double time_limit = 2.0;  // seconds for the whole call; <= 0: no time limit
  long long max_kicks = -1; // cap on kicks; < 0: none. With neither a time limit nor a cap,
                            // the kick budget is 100 n (so the call always ends).
  std::uint64_t seed = 0;   // seeds the kicks
  int neighbours = 10;      // candidate-list size K, clamped to [1, n - 1]
};

// Improves a closed tour of inst in place and returns its length. `tour` must be a
// permutation of 0..n-1 (std::invalid_argument otherwise); an empty tour is replaced by the
// nearest-neighbour tour from node 0 first. The descent always runs (it stops early only if
// the time limit expires during it); with p.perturb the kick phase follows until the time
// limit or max_kicks ends it. iterations (optional) gets the number of kicks; timed_out
// (optional) is set to whether the time limit ended the run.
//
// Candidate lists: brute force (O(n^2 log K)) for n <= 5000 or instances without
// coordinates, a uniform grid over the coordinates above that.
double ImproveTour(const Instance& inst, std::vector<int>& tour, const LocalSearchParams& p,
                   long long* iterations = nullptr, bool* timed_out = nullptr);

// Registered twice: "two_opt" (perturb = false: the descent from the nearest-neighbour tour)
// and "local_search" (the descent, then kicks until options.time_limit; with time_limit <= 0
// the 100 n kick budget applies). Open paths are solved through ReduceOpenPathToTour (which
// builds an (n+1)^2 matrix). Summary: method "two_opt" / "local_search", termination
// kTimeLimit when the time limit ended the run (the normal case for local_search) and
// kFeasible otherwise, optimal = false, lower_bound = -1, iterations = kicks.
class LocalSearch : public Solver {
 public:
  explicit LocalSearch(bool perturb) : perturb_(perturb) {}
  Result Solve(const Problem& problem, const Options& options) const override;

 private:
  bool perturb_;
};

}  // namespace castbench::tour
