#include "algorithms/tour/one_tree.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace castbench::tour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Priority of an edge state in the 1-tree: forced first, then free, forbidden last. Prim
// under the lexicographic key (priority, cost) builds the cheapest tree that holds every
// forced edge and as few forbidden ones as the graph allows.
constexpr signed char kPriority[3] = {1, 0, 2};  // indexed by EdgeConstraints::State

struct Workspace {
  std::vector<double> key;
  std::vector<signed char> prio;
  std::vector<int> parent;
  std::vector<int> rest;

  void Resize(int n) {
    key.resize(n);
    prio.resize(n);
    parent.resize(n);
    rest.reserve(n);
  }
};

template <bool kConstrained>
double OneTreeImpl(const Instance& inst, const double* pi, int special, const EdgeConstraints* c,
                   Workspace& ws, OneTreeBoundResult* out) {
  const int n = inst.size();
  ws.Resize(n);
  out->edges.clear();
  out->degree.assign(n, 0);
  out->feasible = true;
  auto pen = [pi](int i) { return pi ? pi[i] : 0.0; };
  auto prio_of = [c](int i, int j) -> signed char {
    if constexpr (kConstrained) {
      return kPriority[static_cast<int>((*c)(i, j))];
    } else {
      (void)c, (void)i, (void)j;
      return 0;
    }
  };
  auto better = [](signed char pa, double ka, signed char pb, double kb) {
    if constexpr (kConstrained) {
      return pa < pb || (pa == pb && ka < kb);
    } else {
      (void)pa, (void)pb;
      return ka < kb;
    }
  };

  double total = 0;
  double pi_sum = 0;
  for (int i = 0; i < n; ++i) pi_sum += pen(i);

  // Prim on the nodes other than `special`, from the lowest-numbered one.
  const int root = special == 0 ? 1 : 0;
  ws.rest.clear();
  for (int v = 0; v < n; ++v)
    if (v != special && v != root) ws.rest.push_back(v);
  int best = -1;
  {
    const double pr = pen(root);
    for (int k = 0; k < static_cast<int>(ws.rest.size()); ++k) {
      const int v = ws.rest[k];
      ws.key[v] = inst(root, v) + pr + pen(v);
      ws.prio[v] = prio_of(root, v);
      ws.parent[v] = root;
      if (best < 0 || better(ws.prio[v], ws.key[v], ws.prio[ws.rest[best]], ws.key[ws.rest[best]]))
        best = k;
    }
  }
  // `rest` stays in ascending order (compacted in place as nodes join), so each pass reads
  // the row of the new tree node front to back.
  int m = static_cast<int>(ws.rest.size());
  while (m > 0) {
    const int u = ws.rest[best];
    total += ws.key[u];
    if (ws.prio[u] == kPriority[EdgeConstraints::kForbidden]) out->feasible = false;
    const int p = ws.parent[u];
    out->edges.emplace_back(std::min(p, u), std::max(p, u));
    ++out->degree[p];
    ++out->degree[u];
    // Relax the keys from u, drop u from `rest` and find the next node, in one pass.
    const double pu = pen(u);
    const int skip = best;
    best = -1;
    signed char best_prio = 0;
    double best_key = kInf;
    int kept = 0;
    for (int k = 0; k < m; ++k) {
      if (k == skip) continue;
      const int v = ws.rest[k];
      ws.rest[kept] = v;
      const double w = inst(u, v) + pu + pen(v);
      const signed char pr = prio_of(u, v);
      if (better(pr, w, ws.prio[v], ws.key[v])) {
        ws.key[v] = w;
        ws.prio[v] = pr;
        ws.parent[v] = u;
      }
      if (best < 0 || better(ws.prio[v], ws.key[v], best_prio, best_key)) {
        best = kept;
        best_prio = ws.prio[v];
        best_key = ws.key[v];
      }
      ++kept;
    }
    m = kept;
  }
  ws.rest.clear();

  // The two best edges at the special node.
  int a = -1, b = -1;
  signed char pa = 0, pb = 0;
  double ka = kInf, kb = kInf;
  const double ps = pen(special);
  for (int v = 0; v < n; ++v) {
    if (v == special) continue;
    const double w = inst(special, v) + ps + pen(v);
    const signed char pr = prio_of(special, v);
    if (a < 0 || better(pr, w, pa, ka)) {
      b = a, pb = pa, kb = ka;
      a = v, pa = pr, ka = w;
    } else if (b < 0 || better(pr, w, pb, kb)) {
      b = v, pb = pr, kb = w;
    }
  }
  for (const auto& [v, pr, k] : {std::tuple{a, pa, ka}, std::tuple{b, pb, kb}}) {
    total += k;
    if (pr == kPriority[EdgeConstraints::kForbidden]) out->feasible = false;
    out->edges.emplace_back(std::min(special, v), std::max(special, v));
    ++out->degree[special];
    ++out->degree[v];
  }
  return total - 2.0 * pi_sum;
}

double OneTree(const Instance& inst, const double* pi, int special, const EdgeConstraints* c,
               Workspace& ws, OneTreeBoundResult* out) {
  if (c != nullptr) return OneTreeImpl<true>(inst, pi, special, c, ws, out);
  return OneTreeImpl<false>(inst, pi, special, c, ws, out);
}

// The cycle of a 1-tree whose nodes all have degree 2, from node 0.
std::vector<int> CycleFromEdges(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<int> adj(2 * static_cast<std::size_t>(n), -1);
  for (const auto& [i, j] : edges) {
    adj[2 * i + (adj[2 * i] < 0 ? 0 : 1)] = j;
    adj[2 * j + (adj[2 * j] < 0 ? 0 : 1)] = i;
  }
  std::vector<int> tour;
  tour.reserve(n);
  int prev = -1, cur = 0;
  for (int k = 0; k < n; ++k) {
    tour.push_back(cur);
    const int next = adj[2 * cur] != prev ? adj[2 * cur] : adj[2 * cur + 1];
    prev = cur;
    cur = next;
  }
  return tour;
}

double NearestNeighbourLength(const Instance& inst) {
  const int n = inst.size();
  std::vector<char> seen(n, 0);
  int cur = 0;
  seen[0] = 1;
  double len = 0;
  for (int k = 1; k < n; ++k) {
    int best = -1;
    double bd = kInf;
    for (int v = 0; v < n; ++v) {
      if (!seen[v] && inst(cur, v) < bd) {
        bd = inst(cur, v);
        best = v;
      }
    }
    seen[best] = 1;
    len += bd;
    cur = best;
  }
  return len + inst(cur, 0);
}

}  // namespace

double ComputeOneTree(const Instance& inst, const double* pi, int special,
                      const EdgeConstraints* constraints, OneTreeBoundResult* out) {
  Workspace ws;
  return OneTree(inst, pi, special, constraints, ws, out);
}

OneTreeBoundResult HeldKarpBound(const Instance& inst, const HeldKarpOptions& options,
                                 const std::vector<double>& initial_pi,
                                 const EdgeConstraints* constraints) {
  const int n = inst.size();
  OneTreeBoundResult best;
  best.pi.assign(n, 0.0);
  if (static_cast<int>(initial_pi.size()) == n) best.pi = initial_pi;
  if (n <= 2) {
    best.is_tour = true;
    best.bound = n == 2 ? 2.0 * inst(0, 1) : 0.0;
    for (int i = 0; i < n; ++i) best.tour.push_back(i);
    if (n == 2) best.edges = {{0, 1}, {0, 1}};
    best.degree.assign(n, 2);
    return best;
  }
  const int special = std::clamp(options.special, 0, n - 1);
  const double ub = options.upper_bound > 0 ? options.upper_bound : NearestNeighbourLength(inst);
  const int max_it = std::max(1, options.max_iterations);
  const int period = options.lambda_period > 0
                         ? options.lambda_period
                         : std::max(5, std::min(std::max(10, n / 2), max_it / 20));

  Workspace ws;
  OneTreeBoundResult cur;
  std::vector<double> pi = best.pi;
  std::vector<double> g_prev(n, 0.0);
  double lambda = options.initial_lambda > 0 ? options.initial_lambda : 2.0;
  best.bound = -kInf;
  int since_best = 0;
  for (int it = 0; it < max_it; ++it) {
    if (it > 0 && options.deadline != nullptr && options.deadline->Expired()) {
      best.timed_out = true;
      break;
    }
    const double value = OneTree(inst, pi.data(), special, constraints, ws, &cur);
    ++best.iterations;
    if (!cur.feasible) {
      best.feasible = false;
      best.bound = kInf;
      best.edges = std::move(cur.edges);
      best.degree = std::move(cur.degree);
      return best;
    }
    if (!std::isfinite(value)) break;  // cannot happen for finite distances; never report it
    bool tour = true;
    double norm2 = 0;
    for (int i = 0; i < n; ++i) {
      const int g = cur.degree[i] - 2;
      if (g != 0) tour = false;
    }
    if (tour) {
      best.is_tour = true;
      best.tour = CycleFromEdges(n, cur.edges);
      double len = 0;
      for (int k = 0; k < n; ++k) len += inst(best.tour[k], best.tour[(k + 1) % n]);
      best.bound = len;
      best.pi = pi;
      best.edges = std::move(cur.edges);
      best.degree = std::move(cur.degree);
      return best;
    }
    if (value > best.bound) {
      best.bound = value;
      best.pi = pi;
      best.edges = cur.edges;
      best.degree = cur.degree;
      since_best = 0;
    } else {
      ++since_best;
    }
    if (best.bound > options.stop_above) break;
    if (it + 1 == max_it) break;
    // Direction: the subgradient (degree - 2), smoothed with the previous one (Volgenant &
    // Jonker 1982); the special node's degree is always 2.
    std::vector<double>& dir = g_prev;  // updated in place: dir = 0.7 g + 0.3 g_prev
    for (int i = 0; i < n; ++i) {
      const double g = static_cast<double>(cur.degree[i] - 2);
      dir[i] = it == 0 ? g : 0.7 * g + 0.3 * dir[i];
      norm2 += dir[i] * dir[i];
    }
    if (!(norm2 > 0)) break;
    // Polyak step towards the upper bound, measured from the best bound so far rather than
    // the current value: a bad step then does not make the next one longer.
    const double gap = std::max(ub - best.bound, 1e-9 * std::max(1.0, std::abs(best.bound)));
    const double t = lambda * gap / norm2;
    for (int i = 0; i < n; ++i) pi[i] += t * dir[i];
    if (since_best >= period) {
      lambda *= 0.5;  // no progress for a while: shorter steps
      since_best = 0;
      if (lambda < options.min_lambda) break;
    }
  }
  if (!std::isfinite(best.bound)) best.bound = 0.0;  // distances are >= 0
  return best;
}

OneTreeBoundResult HeldKarpBound(const Instance& inst, double upper_bound, int max_iterations,
                                 const Deadline* deadline) {
  HeldKarpOptions o;
  o.upper_bound = upper_bound;
  o.max_iterations = max_iterations;
  o.deadline = deadline;
  return HeldKarpBound(inst, o);
}

}  // namespace castbench::tour
