// The paper's method (section 2.2, Figures 9-10): a decision tree over every visiting order.
// From the start, each level chooses one of the remaining features, so an open path over N
// features has N! leaves (a closed tour over n nodes: (n-1)!, start fixed). Every leaf is
// evaluated; the shortest is the answer. Exact, but factorial: the solver refuses instances
// with more than Options::enumerate_max_nodes nodes to order.
#pragma once

#include <functional>

#include "algorithms/tour/solver.h"

namespace castbench::tour {

struct EnumerationStats {
  long long count = 0;  // orders visited
  double shortest = 0, longest = 0, mean = 0;
  std::vector<int> shortest_order, longest_order;  // first found in lexicographic order
};

// Visits every order (depth-first, children in increasing node index). `visit`, if given,
// sees each complete order with its length. Cost grows as (nodes to order)!.
EnumerationStats EnumerateAllOrders(
    const Problem& problem,
    const std::function<void(const std::vector<int>&, double)>& visit = nullptr);

// Number of nodes the decision tree orders: n - 1 (the start is fixed).
inline int NodesToOrder(const Problem& problem) { return problem.size() - 1; }

class Enumerate : public Solver {
 public:
  Result Solve(const Problem& problem, const Options& options) const override;
};

}  // namespace castbench::tour
