// The tour family's methods, registered explicitly. Adding a method = one file pair and one
// line here; the conformance tests, accuracy runs and benchmarks pick it up by name.
#include <memory>

#include "algorithms/tour/auto_select.h"
#include "algorithms/tour/branch_bound.h"
#include "algorithms/tour/enumerate.h"
#include "algorithms/tour/held_karp.h"
#include "algorithms/tour/local_search.h"
#include "algorithms/tour/nearest_neighbor.h"
#include "algorithms/tour/solver.h"

namespace castbench::tour {

const Registry<Solver>& Solvers() {
  static const Registry<Solver> registry = [] {
    Registry<Solver> r("tour");
    r.Add("auto", "default: held_karp for n <= 16, branch_bound for n <= 60, else local_search",
          std::make_unique<AutoSelect>());
    r.Add("enumerate", "the paper's decision tree over all N! orders (exact, refuses large N)",
          std::make_unique<Enumerate>());
    r.Add("held_karp", "Held-Karp dynamic programming, exact, O(2^n n^2), memory-checked",
          std::make_unique<HeldKarp>());
    r.Add("branch_bound", "branch and bound on Held-Karp 1-tree bounds (exact, time-limited)",
          std::make_unique<BranchBound>());
    r.Add("nearest_neighbor", "nearest-neighbour construction, O(n^2)",
          std::make_unique<NearestNeighbor>());
    r.Add("two_opt", "2-opt + Or-opt descent with neighbour lists and don't-look bits",
          std::make_unique<LocalSearch>(false));
    r.Add("local_search", "2-opt + Or-opt, then iterated perturbation under the time limit",
          std::make_unique<LocalSearch>(true));
    return r;
  }();
  return registry;
}

}  // namespace castbench::tour
