#include "algorithms/tour/auto_select.h"

#include <algorithm>

#include "algorithms/core/timer.h"

namespace castbench::tour {

Result AutoSelect::Solve(const Problem& problem, const Options& options) const {
  Result r;
  if (!CheckInput(problem, options, "auto", &r)) return r;
  Stopwatch watch;
  const int n = problem.size();
  const auto& solvers = Solvers();
  if (n <= kHeldKarpMax) {
    r = solvers.Get("held_karp").Solve(problem, options);
    r.summary.message = "auto: held_karp (n = " + std::to_string(n) +
                        " <= " + std::to_string(kHeldKarpMax) + "); " + r.summary.message;
  } else if (n <= kBranchBoundMax) {
    r = solvers.Get("branch_bound").Solve(problem, options);
    r.summary.message = "auto: branch_bound (n = " + std::to_string(n) +
                        " <= " + std::to_string(kBranchBoundMax) + ")";
    if (!r.summary.optimal) {
      Options ls = options;
      ls.time_limit = options.time_limit > 0 ? std::max(0.1, options.time_limit * 0.5) : 2.0;
      Result h = solvers.Get("local_search").Solve(problem, ls);
      if (IsUsable(h.summary.termination) && (r.order.empty() || h.length < r.length)) {
        const double bound = r.summary.lower_bound;
        r.order = h.order;
        r.length = h.length;
        r.summary.method = "branch_bound+local_search";
        r.summary.lower_bound = bound;
      }
      r.summary.message += "; branch_bound stopped at the time limit, not proven optimal";
    }
  } else {
    r = solvers.Get("local_search").Solve(problem, options);
    r.summary.message = "auto: local_search (n = " + std::to_string(n) + " > " +
                        std::to_string(kBranchBoundMax) + ")";
  }
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::tour
