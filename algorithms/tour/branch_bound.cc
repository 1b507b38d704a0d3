#include "algorithms/tour/branch_bound.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "algorithms/tour/one_tree.h"

namespace castbench::tour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double CycleLength(const Instance& inst, const std::vector<int>& tour) {
  const int n = static_cast<int>(tour.size());
  double len = 0;
  for (int k = 0; k < n; ++k) len += inst(tour[k], tour[(k + 1) % n]);
  return len;
}

// ---------------------------------------------------------------------------------------
// First tour: nearest neighbour, then 2-opt and Or-opt on neighbour lists.

std::vector<std::vector<int>> NeighbourLists(const Instance& inst, int k) {
  const int n = inst.size();
  k = std::min(k, n - 1);
  std::vector<std::vector<int>> lists(n);
  std::vector<int> others;
  for (int i = 0; i < n; ++i) {
    others.clear();
    for (int j = 0; j < n; ++j)
      if (j != i) others.push_back(j);
    auto closer = [&](int a, int b) {
      const double da = inst(i, a), db = inst(i, b);
      return da < db || (da == db && a < b);
    };
    std::partial_sort(others.begin(), others.begin() + k, others.end(), closer);
    lists[i].assign(others.begin(), others.begin() + k);
  }
  return lists;
}

std::vector<int> NearestNeighbourTour(const Instance& inst, int first) {
  const int n = inst.size();
  std::vector<char> seen(n, 0);
  std::vector<int> tour{first};
  seen[first] = 1;
  for (int k = 1; k < n; ++k) {
    const int cur = tour.back();
    int best = -1;
    double bd = kInf;
    for (int v = 0; v < n; ++v) {
      if (!seen[v] && inst(cur, v) < bd) {
        bd = inst(cur, v);
        best = v;
      }
    }
    seen[best] = 1;
    tour.push_back(best);
  }
  return tour;
}

class LocalSearch {
 public:
  LocalSearch(const Instance& inst, const std::vector<std::vector<int>>& neighbours,
              const Deadline& deadline)
      : inst_(inst), nb_(neighbours), deadline_(deadline), n_(inst.size()) {}

  // Improves `tour` in place until neither move finds a gain (or the deadline).
  void Run(std::vector<int>& tour) {
    t_ = std::move(tour);
    pos_.assign(n_, 0);
    for (int i = 0; i < n_; ++i) pos_[t_[i]] = i;
    if (n_ >= 5) {
      bool improved = true;
      while (improved && !deadline_.Expired()) {
        improved = TwoOpt();
        improved = OrOpt() || improved;
      }
    }
    tour = std::move(t_);
  }

 private:
  int Succ(int v) const { return t_[pos_[v] + 1 == n_ ? 0 : pos_[v] + 1]; }
  int Pred(int v) const { return t_[pos_[v] == 0 ? n_ - 1 : pos_[v] - 1]; }
  double d(int a, int b) const { return inst_(a, b); }
  bool Gain(double g, double scale) const { return g > 1e-10 * std::max(1.0, scale); }

  // Reverses the tour between positions i and j (inclusive, going forward), or the
  // complementary stretch when that is shorter: the same cycle either way.
  void Reverse(int i, int j) {
    int len = (j - i + n_) % n_ + 1;
    if (2 * len > n_) {
      const int ni = (j + 1) % n_, nj = (i - 1 + n_) % n_;
      i = ni, j = nj;
      len = n_ - len;
    }
    for (int k = 0; k < len / 2; ++k) {
      const int a = (i + k) % n_, b = (j - k + n_) % n_;
      std::swap(t_[a], t_[b]);
      pos_[t_[a]] = a;
      pos_[t_[b]] = b;
    }
  }

  // First-improvement 2-opt: for each node a and each tour neighbour b of it, the first
  // candidate c (closer to a than b) whose exchange shortens the tour.
  bool TwoOpt() {
    bool any = false;
    bool improved = true;
    while (improved && !deadline_.Expired()) {
      improved = false;
      for (int a = 0; a < n_; ++a) {
        for (int dir = 0; dir < 2; ++dir) {
          const int b = dir == 0 ? Succ(a) : Pred(a);
          const double dab = d(a, b);
          for (int c : nb_[a]) {
            const double dac = d(a, c);
            if (dac >= dab) break;
            const int e = dir == 0 ? Succ(c) : Pred(c);
            if (c == b || e == a) continue;
            if (!Gain(dab + d(c, e) - dac - d(b, e), dab)) continue;
            if (dir == 0) {
              Reverse(pos_[b], pos_[c]);  // a b ... c e  ->  a c ... b e
            } else {
              Reverse(pos_[c], pos_[b]);  // e c ... b a  ->  e b ... c a
            }
            improved = any = true;
            break;
          }
        }
      }
    }
    return any;
  }

  // Moves a segment of 1-3 nodes next to one of the neighbours of its ends, either way round.
  bool OrOpt() {
    bool any = false;
    for (int len = 1; len <= 3; ++len) {
      if (n_ - len < 3) break;
      for (int i = 0; i < n_; ++i) {
        if (deadline_.Expired()) return any;
        const int s1 = t_[i];
        const int s2 = t_[(i + len - 1) % n_];
        const int p = Pred(s1), nx = Succ(s2);
        const double removed = d(p, s1) + d(s2, nx) - d(p, nx);
        if (!Gain(removed, removed)) continue;
        auto in_segment = [&](int v) { return (pos_[v] - i + n_) % n_ < len; };
        double best_gain = 0;
        int best_u = -1;
        bool best_reversed = false;
        for (int end = 0; end < 2; ++end) {
          const int s = end == 0 ? s1 : s2;      // the segment end next to c
          const int other = end == 0 ? s2 : s1;  // the other end
          for (int c : nb_[s]) {
            if (in_segment(c)) continue;
            if (d(c, s) >= removed) break;
            // u, v consecutive after the removal; the segment goes between them.
            for (int side = 0; side < 2; ++side) {
              int u, v;
              if (side == 0) {
                u = c, v = Succ(c);
              } else {
                u = Pred(c), v = c;
              }
              if (u == p) v = nx;  // after removal p is followed by nx
              if (in_segment(u) || in_segment(v) || (u == p && v == nx)) continue;
              // side 0: u=c next to s; side 1: v=c next to s.
              const double added =
                  side == 0 ? d(u, s) + d(other, v) - d(u, v) : d(u, other) + d(s, v) - d(u, v);
              const double g = removed - added;
              if (Gain(g, removed) && g > best_gain) {
                best_gain = g;
                best_u = u;
                // Forward (s1 first after u) unless the end next to u is s2.
                const int first = side == 0 ? s : other;
                best_reversed = first == s2 && len > 1;
              }
            }
          }
        }
        if (best_u < 0) continue;
        Move(i, len, best_u, best_reversed);
        any = true;
      }
    }
    return any;
  }

  // Removes the segment at positions i..i+len-1 and puts it right after node u.
  void Move(int i, int len, int u, bool reversed) {
    std::vector<int> seg(len);
    for (int k = 0; k < len; ++k) seg[k] = t_[(i + k) % n_];
    if (reversed) std::reverse(seg.begin(), seg.end());
    std::vector<int> out;
    out.reserve(n_);
    for (int k = 0; k < n_ - len; ++k) {
      const int v = t_[(i + len + k) % n_];
      out.push_back(v);
      if (v == u) out.insert(out.end(), seg.begin(), seg.end());
    }
    t_ = std::move(out);
    for (int k = 0; k < n_; ++k) pos_[t_[k]] = k;
  }

  const Instance& inst_;
  const std::vector<std::vector<int>>& nb_;
  const Deadline& deadline_;
  int n_;
  std::vector<int> t_;
  std::vector<int> pos_;
};

// Best of nearest neighbour + local search from a few starts (always `first` among them),
// then iterated local search: double-bridge kicks (Martin, Otto & Felten 1991) on
// positions drawn from Rng(seed), a fixed number of them, so the tour is reproducible.
std::vector<int> InitialTour(const Instance& inst, int first, std::uint64_t seed,
                             const Deadline& deadline) {
  const int n = inst.size();
  const auto nb = NeighbourLists(inst, 10);
  LocalSearch ls(inst, nb, deadline);
  const int starts = n <= 200 ? std::min(n, 10) : (n <= 1000 ? 3 : 1);
  std::vector<int> best;
  double best_len = kInf;
  for (int k = 0; k < starts; ++k) {
    const int s = (first + static_cast<int>(static_cast<long long>(k) * n / starts)) % n;
    std::vector<int> tour = NearestNeighbourTour(inst, s);
    ls.Run(tour);
    const double len = CycleLength(inst, tour);
    if (len < best_len) {
      best_len = len;
      best = std::move(tour);
    }
    if (deadline.Expired()) return best;
  }
  if (n < 8) return best;
  const long long nn = static_cast<long long>(n) * n;
  const long long kicks = n <= 200 ? 30LL * n : std::max(100LL, 30'000'000LL / nn);
  Rng rng(seed);
  std::vector<int> tour;
  for (long long k = 0; k < kicks && !deadline.Expired(); ++k) {
    // Cut points 0 < p1 < p2 < p3 < n: A B C D -> A C B D.
    int cut[3];
    do {
      for (int& c : cut) c = 1 + static_cast<int>(rng.Below(static_cast<std::uint64_t>(n - 1)));
      std::sort(cut, cut + 3);
    } while (cut[0] == cut[1] || cut[1] == cut[2]);
    tour.clear();
    tour.insert(tour.end(), best.begin(), best.begin() + cut[0]);
    tour.insert(tour.end(), best.begin() + cut[1], best.begin() + cut[2]);
    tour.insert(tour.end(), best.begin() + cut[0], best.begin() + cut[1]);
    tour.insert(tour.end(), best.begin() + cut[2], best.end());
    ls.Run(tour);
    const double len = CycleLength(inst, tour);
    if (len < best_len - 1e-12 * std::max(1.0, best_len)) {
      best_len = len;
      best = tour;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------
// Edge constraints with propagation.

struct Decision {
  int a, b;
  bool force;
};

class ConstraintState {
 public:
  explicit ConstraintState(int n)
      : n_(n), edges_(n), forced_deg_(n, 0), allowed_(n, n - 1), end_(n), size_(n, 1) {
    std::iota(end_.begin(), end_.end(), 0);
  }

  // Applies a decision and everything it implies; false if no tour is left.
  bool Apply(const Decision& d) {
    queue_.clear();
    queue_.push_back(d);
    while (!queue_.empty()) {
      const Decision q = queue_.back();
      queue_.pop_back();
      if (!(q.force ? Force(q.a, q.b) : Forbid(q.a, q.b))) return false;
    }
    return true;
  }

  const EdgeConstraints& edges() const { return edges_; }
  int forced_degree(int v) const { return forced_deg_[v]; }

 private:
  bool Force(int a, int b) {
    const signed char s = edges_(a, b);
    if (s == EdgeConstraints::kForced) return true;
    if (s == EdgeConstraints::kForbidden) return false;
    if (forced_deg_[a] == 2 || forced_deg_[b] == 2) return false;
    // a and b are ends of forced paths (or alone); end_ links the two ends of each path.
    const int ea = end_[a], eb = end_[b];
    if (ea == b) {
      if (size_[a] != n_) return false;  // would close a subtour
      edges_.Set(a, b, EdgeConstraints::kForced);
      ++forced_deg_[a], ++forced_deg_[b];
      return true;  // the Hamiltonian cycle is complete (degree rule forbids the rest)
    }
    edges_.Set(a, b, EdgeConstraints::kForced);
    ++forced_deg_[a], ++forced_deg_[b];
    const int size = size_[a] + size_[b];
    end_[ea] = eb, end_[eb] = ea;
    size_[ea] = size_[eb] = size;
    for (int v : {a, b}) {
      if (forced_deg_[v] != 2) continue;
      for (int w = 0; w < n_; ++w)
        if (w != v && edges_(v, w) == EdgeConstraints::kFree) queue_.push_back({v, w, false});
    }
    // Close the tour, or forbid the edge that would close a subtour (none for a single edge).
    if (size > 2) queue_.push_back({ea, eb, size == n_});
    return true;
  }

  bool Forbid(int a, int b) {
    const signed char s = edges_(a, b);
    if (s == EdgeConstraints::kForbidden) return true;
    if (s == EdgeConstraints::kForced) return false;
    edges_.Set(a, b, EdgeConstraints::kForbidden);
    --allowed_[a], --allowed_[b];
    for (int v : {a, b}) {
      if (allowed_[v] < 2) return false;
      if (allowed_[v] == 2 && forced_deg_[v] < 2) {
        for (int w = 0; w < n_; ++w)
          if (w != v && edges_(v, w) == EdgeConstraints::kFree) queue_.push_back({v, w, true});
      }
    }
    return true;
  }

  int n_;
  EdgeConstraints edges_;
  std::vector<int> forced_deg_;
  std::vector<int> allowed_;  // edges at the node not forbidden
  std::vector<int> end_;      // for the end of a forced path: the other end
  std::vector<int> size_;     // for the end of a forced path: its node count
  std::vector<Decision> queue_;
};

// ---------------------------------------------------------------------------------------
// The search.

struct SearchNode {
  std::vector<Decision> decisions;  // from the root, in order
  std::vector<double> pi;
  double bound = 0;
};

struct TourSolution {
  std::vector<int> tour;
  double length = kInf;
  double lower_bound = 0;
  bool optimal = false;
  long long nodes = 0;
};

class Search {
 public:
  Search(const Instance& inst, std::vector<Decision> root, std::uint64_t seed,
         const Deadline& deadline, long long max_nodes)
      : inst_(inst),
        n_(inst.size()),
        integral_(inst.integral()),
        seed_(seed),
        deadline_(deadline),
        root_(std::move(root)),
        max_nodes_(max_nodes) {}

  TourSolution Run(int first) {
    TourSolution out;
    out.tour = InitialTour(inst_, first, seed_, deadline_);
    ub_ = CycleLength(inst_, out.tour);
    best_ = &out;
    out.length = ub_;

    ConstraintState root_state(n_);
    for (const Decision& d : root_)
      if (!root_state.Apply(d)) return Finish(out, 0.0);  // cannot happen for valid roots

    HeldKarpOptions o = Options(false);
    const OneTreeBoundResult root = HeldKarpBound(inst_, o, {}, &root_state.edges());
    ++out.nodes;
    if (root.is_tour) Offer(root);
    if (root.is_tour || !root.feasible || Prunable(root.bound)) {
      out.optimal = true;
      return Finish(out, ub_);
    }
    if (root.timed_out) return Finish(out, root.bound);

    std::vector<SearchNode> stack;
    stack.push_back(SearchNode{root_, root.pi, root.bound});
    while (!stack.empty()) {
      if (deadline_.Expired() || (max_nodes_ >= 0 && out.nodes >= max_nodes_)) {
        return Finish(out, OpenBound(stack, kInf));
      }
      SearchNode node = std::move(stack.back());
      stack.pop_back();
      if (Prunable(node.bound)) continue;
      ConstraintState state(n_);
      bool feasible = true;
      for (const Decision& d : node.decisions) feasible = feasible && state.Apply(d);
      if (!feasible) continue;  // cannot happen: the node was feasible when it was made
      std::vector<SearchNode> kids;
      bool timed_out = false;
      for (std::vector<Decision>& extra : Branch(state, node.pi)) {
        ConstraintState cs = state;
        bool ok = true;
        for (const Decision& d : extra) ok = ok && cs.Apply(d);
        if (!ok) continue;
        const OneTreeBoundResult r = HeldKarpBound(inst_, Options(true), node.pi, &cs.edges());
        ++out.nodes;
        if (r.timed_out) {
          timed_out = true;
          break;
        }
        if (!r.feasible) continue;
        if (r.is_tour) {
          Offer(r);
          continue;
        }
        if (Prunable(r.bound)) continue;
        SearchNode kid{node.decisions, r.pi, r.bound};
        kid.decisions.insert(kid.decisions.end(), extra.begin(), extra.end());
        kids.push_back(std::move(kid));
      }
      if (timed_out) return Finish(out, OpenBound(stack, node.bound));
      std::sort(kids.begin(), kids.end(),
                [](const SearchNode& x, const SearchNode& y) { return x.bound > y.bound; });
      for (SearchNode& k : kids) stack.push_back(std::move(k));
    }
    out.optimal = true;
    return Finish(out, ub_);
  }

 private:
  // Subgradient settings: a long ascent at the root; short ones, with short steps, from the
  // parent's penalties below it.
  HeldKarpOptions Options(bool child) const {
    HeldKarpOptions o;
    o.max_iterations = child ? 60 : std::max(1000, 20 * n_);
    o.upper_bound = ub_;
    o.special = n_ - 1;
    o.deadline = &deadline_;
    o.stop_above = integral_ ? ub_ - 1.0 + Tolerance() : ub_ * (1.0 - 1e-12);
    if (child) {
      o.initial_lambda = 0.5;
      o.lambda_period = 10;
      o.min_lambda = 1e-3;
    }
    return o;
  }

  double Tolerance() const { return 1e-9 * std::max(1.0, std::abs(ub_)); }

  // No tour better than the incumbent below a node with this bound.
  bool Prunable(double bound) const {
    if (integral_) return bound > ub_ - 1.0 + Tolerance();  // ceil(bound) >= ub
    return bound >= ub_ * (1.0 - 1e-12);
  }

  void Offer(const OneTreeBoundResult& r) {
    if (r.bound < ub_) {
      ub_ = r.bound;
      best_->tour = r.tour;
      best_->length = r.bound;
    }
  }

  // The least bound over the open nodes (and `extra`, a node being branched), capped by ub.
  double OpenBound(const std::vector<SearchNode>& stack, double extra) const {
    double lb = Prunable(extra) ? ub_ : extra;
    for (const SearchNode& s : stack)
      if (!Prunable(s.bound)) lb = std::min(lb, s.bound);
    return std::min(lb, ub_);
  }

  TourSolution& Finish(TourSolution& out, double lower_bound) {
    out.length = ub_;
    double lb = std::min(lower_bound, ub_);
    if (integral_) lb = std::min(ub_, std::ceil(lb - Tolerance()));
    out.lower_bound = out.optimal ? ub_ : std::max(0.0, lb);
    return out;
  }

  // The children of a node (as the decisions to add), from its 1-tree at `pi`.
  std::vector<std::vector<Decision>> Branch(const ConstraintState& state,
                                            const std::vector<double>& pi) {
    OneTreeBoundResult tree;
    ComputeOneTree(inst_, pi.data(), n_ - 1, &state.edges(), &tree);
    // The node of degree > 2 at the free tree edge of largest cost under pi (lowest index on
    // ties): that edge is the least likely to be in a tour, so excluding it comes first.
    int i = -1;
    double worst = -kInf;
    for (const auto& [a, b] : tree.edges) {
      if (state.edges()(a, b) != EdgeConstraints::kFree) continue;
      const double c = inst_(a, b) + pi[a] + pi[b];
      for (int v : {a, b}) {
        if (tree.degree[v] <= 2) continue;
        if (c > worst || (c == worst && v < i)) {
          worst = c;
          i = v;
        }
      }
    }
    if (i < 0) {  // a tour (not reached: the node's bound evaluation would have stopped)
      if (tree.feasible) {
        OneTreeBoundResult t = HeldKarpBound(inst_, Options(true), pi, &state.edges());
        if (t.is_tour) Offer(t);
      }
      return {};
    }
    // Its free tree edges, most expensive (under pi) first.
    std::vector<int> free;
    for (const auto& [a, b] : tree.edges) {
      if (a != i && b != i) continue;
      const int j = a == i ? b : a;
      if (state.edges()(i, j) == EdgeConstraints::kFree) free.push_back(j);
    }
    auto cost = [&](int j) { return inst_(i, j) + pi[j]; };
    std::sort(free.begin(), free.end(),
              [&](int x, int y) { return cost(x) > cost(y) || (cost(x) == cost(y) && x < y); });
    std::vector<std::vector<Decision>> kids;
    if (free.empty()) return kids;  // cannot happen: forced edges are at most 2
    const int e1 = free[0];
    kids.push_back({{i, e1, false}});
    if (state.forced_degree(i) >= 1 || free.size() < 2) {
      kids.push_back({{i, e1, true}});
    } else {
      const int e2 = free[1];
      kids.push_back({{i, e1, true}, {i, e2, false}});
      kids.push_back({{i, e1, true}, {i, e2, true}});
    }
    return kids;
  }

  const Instance& inst_;
  int n_;
  bool integral_;
  std::uint64_t seed_;
  const Deadline& deadline_;
  std::vector<Decision> root_;
  double ub_ = kInf;
  TourSolution* best_ = nullptr;
  long long max_nodes_ = -1;  // Options::max_iterations: a node budget; -1 none
};

}  // namespace

Result BranchBound::Solve(const Problem& problem, const Options& options) const {
  Result r;
  if (!CheckInput(problem, options, "branch_bound", &r)) return r;
  Stopwatch watch;
  const Deadline deadline(options.time_limit);
  r.summary.method = "branch_bound";
  const int n = problem.size();
  const int s = problem.start;

  if (n <= 3) {
    // Every closed tour is optimal; an open path has at most two orders.
    std::vector<int> order{s};
    for (int v = 0; v < n; ++v)
      if (v != s) order.push_back(v);
    if (!problem.closed && n == 3 &&
        TourLength(problem, {s, order[2], order[1]}) < TourLength(problem, order)) {
      std::swap(order[1], order[2]);
    }
    r.order = order;
    r.summary.iterations = 0;
  } else if (problem.closed) {
    Search search(*problem.instance, {}, options.seed, deadline, options.max_iterations);
    TourSolution sol = search.Run(s);
    r.order = RotateToStart(std::move(sol.tour), s);
    r.summary.optimal = sol.optimal;
    r.summary.lower_bound = sol.lower_bound;
    r.summary.iterations = sol.nodes;
  } else {
    const DummyReduction red = ReduceOpenPathToTour(problem);
    Search search(red.instance, {{n, s, true}}, options.seed, deadline, options.max_iterations);
    TourSolution sol = search.Run(n);
    r.order = PathFromDummyTour(problem, sol.tour);
    r.summary.optimal = sol.optimal;
    r.summary.lower_bound = std::max(0.0, sol.lower_bound - red.offset);
    r.summary.iterations = sol.nodes;
  }
  r.length = TourLength(problem, r.order);
  if (n <= 3) r.summary.optimal = true;
  if (r.summary.optimal) {
    r.summary.termination = Termination::kOptimal;
    r.summary.lower_bound = r.length;
  } else {
    const bool capped =
        options.max_iterations >= 0 && r.summary.iterations >= options.max_iterations;
    r.summary.termination = capped ? Termination::kMaxIterations : Termination::kTimeLimit;
    r.summary.lower_bound = std::min(r.summary.lower_bound, r.length);
    r.summary.message = capped ? "node budget (max_iterations) reached before optimality was proven"
                               : "time limit reached before optimality was proven";
  }
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::tour
