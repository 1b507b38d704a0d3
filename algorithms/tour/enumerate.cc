#include "algorithms/tour/enumerate.h"

#include "algorithms/core/timer.h"

namespace castbench::tour {

namespace {

struct Walker {
  const Problem& problem;
  const std::function<void(const std::vector<int>&, double)>& visit;
  EnumerationStats stats;
  std::vector<int> order;
  std::vector<char> used;
  long double sum = 0;

  void Leaf(double len) {
    if (problem.closed && order.size() > 1) len += problem.d(order.back(), order.front());
    if (stats.count == 0 || len < stats.shortest) {
      stats.shortest = len;
      stats.shortest_order = order;
    }
    if (stats.count == 0 || len > stats.longest) {
      stats.longest = len;
      stats.longest_order = order;
    }
    ++stats.count;
    sum += len;
    if (visit) visit(order, len);
  }

  void Descend(double len) {
    const int n = problem.size();
    if (static_cast<int>(order.size()) == n) {
      Leaf(len);
      return;
    }
    const int last = order.back();
    for (int v = 0; v < n; ++v) {
      if (used[v]) continue;
      used[v] = 1;
      order.push_back(v);
      Descend(len + problem.d(last, v));
      order.pop_back();
      used[v] = 0;
    }
  }
};

}  // namespace

EnumerationStats EnumerateAllOrders(
    const Problem& problem, const std::function<void(const std::vector<int>&, double)>& visit) {
  Walker w{problem, visit, {}, {}, std::vector<char>(problem.size(), 0)};
  if (problem.size() == 0) return w.stats;
  w.order.reserve(problem.size());
  w.order.push_back(problem.start);
  w.used[problem.start] = 1;
  w.Descend(0.0);
  w.stats.mean = static_cast<double>(w.sum / static_cast<long double>(w.stats.count));
  return w.stats;
}

Result Enumerate::Solve(const Problem& problem, const Options& options) const {
  Result r;
  if (!CheckInput(problem, options, "enumerate", &r)) return r;
  r.summary.method = "enumerate";
  const int k = NodesToOrder(problem);
  if (k > options.enumerate_max_nodes) {
    r.summary.termination = Termination::kRefused;
    r.summary.message = "enumerate visits all " + std::to_string(k) + "! orders of " +
                        std::to_string(k) + " nodes; it refuses more than " +
                        std::to_string(options.enumerate_max_nodes) +
                        " (raise enumerate_max_nodes, or use held_karp or branch_bound)";
    return r;
  }
  Stopwatch watch;
  const EnumerationStats stats = EnumerateAllOrders(problem);
  r.order = stats.shortest_order;
  r.length = TourLength(problem, r.order);
  r.summary.termination = Termination::kOptimal;
  r.summary.optimal = true;
  r.summary.lower_bound = r.length;
  r.summary.iterations = stats.count;
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::tour
