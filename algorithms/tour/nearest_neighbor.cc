#include "algorithms/tour/nearest_neighbor.h"

#include <limits>

#include "algorithms/core/timer.h"

namespace castbench::tour {

std::vector<int> NearestNeighbourOrder(const Instance& inst, int start) {
  const int n = inst.size();
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> used(n, 0);
  int cur = start;
  used[cur] = 1;
  order.push_back(cur);
  for (int k = 1; k < n; ++k) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (used[j]) continue;
      const double d = inst(cur, j);
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    used[best] = 1;
    order.push_back(best);
    cur = best;
  }
  return order;
}

Result NearestNeighbor::Solve(const Problem& problem, const Options& options) const {
  Result r;
  if (!CheckInput(problem, options, "nearest_neighbor", &r)) return r;
  Stopwatch watch;
  r.order = NearestNeighbourOrder(*problem.instance, problem.start);
  r.length = TourLength(problem, r.order);
  r.summary.termination = Termination::kFeasible;
  r.summary.method = "nearest_neighbor";
  // Trivially optimal when there is only one order to choose: a closed tour of <= 3 nodes or
  // an open path of <= 2.
  r.summary.optimal = problem.size() <= (problem.closed ? 3 : 2);
  if (r.summary.optimal) {
    r.summary.termination = Termination::kOptimal;
    r.summary.lower_bound = r.length;
  }
  r.summary.iterations = 1;
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::tour
