// Local search for the symmetric TSP: 2-opt and Or-opt (Croes 1958; Or 1976) restricted to
// K-nearest-neighbour candidate lists with don't-look bits and a queue of active nodes
// (Bentley 1992, "Fast algorithms for geometric traveling salesman problems"), on an array
// tour with a position array, reversing the shorter side of every 2-opt move; an Or-opt move
// moves a segment of 1..3 nodes, either way round, next to a candidate of one of its ends.
//
// With perturbation, an iterated local search follows (Lourenco, Martin & Stuetzle 2003,
// "Iterated local search"): a segment double-bridge kick (two adjacent tour segments swapped,
// Martin, Otto & Felten 1991; usually of at most 50 nodes each, one kick in 20 of up to n/4),
// local re-optimisation from the six kicked nodes only, and "not worse" acceptance, undoing
// a rejected kick from a journal of reversals. The current tour is therefore always the best.
// About 1-3e5 kicks per second for n = 1000; within 0.6 % of the TSPLIB optimum in 2 s on
// pr1002, dsj1000, rat783, u724, d657, gr666, att532, pcb442, lin318, kroA200.
//
// Determinism: every random choice comes from one Rng seeded with the seed, so the same
// instance, tour, seed and max_kicks give the same result. A time limit makes the number of
// kicks (and hence the result) depend on the machine's speed and load; set time_limit <= 0
// and use max_kicks (or the stall rule) for fully reproducible runs (tests).
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/tour/solver.h"

namespace castbench::tour {

struct LocalSearchParams {
  bool perturb = true;       // false: the 2-opt + Or-opt descent only
  double time_limit = 2.0;   // seconds for the whole call; <= 0: no time limit
  long long max_kicks = -1;  // cap on the number of kicks; < 0: no cap
  std::uint64_t seed = 0;    // seeds the kicks
  int neighbours = 10;       // candidate-list size K, clamped to [1, n - 1]
  // Stop after this many consecutive kicks without a new best tour. 0: automatic,
  // max(20000, 1000 n) (about 1-3 s for n = 1000, so rarely binding at the default time
  // limit, but small instances end in milliseconds); < 0: never, unless neither time_limit
  // nor max_kicks is set, when the automatic value applies so that the call always ends.
  long long stall_kicks = 0;
};

// Improves a closed tour of inst in place and returns its length. `tour` must be a
// permutation of 0..n-1 (std::invalid_argument otherwise); an empty tour is first replaced by
// the nearest-neighbour tour from node 0. The descent always runs to a local optimum unless
// the time limit expires during it; with p.perturb (and n >= 8) the kicks follow until the
// time limit, max_kicks or the stall rule ends them. iterations (optional) gets the number of
// kicks; timed_out (optional) is set to whether the time limit ended the run.
//
// Candidate lists: brute force (O(n^2 log K)) up to n = 5000 or for instances without
// coordinates; above that a uniform grid over the coordinates (K nearest in Euclidean
// distance, exact for the Euclidean metrics up to rounding, approximate for GEO).
double ImproveTour(const Instance& inst, std::vector<int>& tour, const LocalSearchParams& p,
                   long long* iterations = nullptr, bool* timed_out = nullptr);

// Registered twice: "two_opt" (perturb = false: the descent from the nearest-neighbour tour
// from problem.start) and "local_search" (the descent, then kicks until options.time_limit
// or the automatic stall rule; options.seed seeds the kicks). Open paths are solved through
// ReduceOpenPathToTour (which builds an (n+1)^2 matrix, so mind the memory for large n).
// Summary: method "two_opt" / "local_search"; termination kTimeLimit when the time limit
// ended the run (the normal case for local_search on large instances), kFeasible otherwise
// (the descent finished, or the stall rule ended the kicks); optimal = false,
// lower_bound = -1, iterations = the number of kicks.
class LocalSearch : public Solver {
 public:
  explicit LocalSearch(bool perturb) : perturb_(perturb) {}
  Result Solve(const Problem& problem, const Options& options) const override;

 private:
  bool perturb_;
};

}  // namespace castbench::tour
