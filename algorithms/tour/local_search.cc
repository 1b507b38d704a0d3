#include "algorithms/tour/local_search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"

namespace castbench::tour {
namespace {

constexpr int kBruteForceLimit = 5000;  // candidate lists by brute force up to this size
constexpr int kMaxSegment = 3;          // Or-opt moves segments of 1..3 nodes
static const int kMaxKickSegment = std::getenv("LS_SEG") ? std::atoi(std::getenv("LS_SEG")) : 50;     // the kick swaps two segments of 1..50 nodes
constexpr long long kDefaultKicksPerNode = 100;

// K nearest neighbours of every node, nearest first (ties by index), with their distances.
struct Candidates {
  int k = 0;
  std::vector<int> node;  // n * k, row-major
  std::vector<double> dist;
};

Candidates BruteForceCandidates(const Instance& inst, int k) {
  const int n = inst.size();
  Candidates c;
  c.k = k;
  c.node.resize(static_cast<std::size_t>(n) * k);
  c.dist.resize(c.node.size());
  std::vector<std::pair<double, int>> row;
  row.reserve(n);
  for (int i = 0; i < n; ++i) {
    row.clear();
    for (int j = 0; j < n; ++j) {
      if (j != i) row.emplace_back(inst(i, j), j);
    }
    std::partial_sort(row.begin(), row.begin() + k, row.end());
    for (int m = 0; m < k; ++m) {
      c.node[static_cast<std::size_t>(i) * k + m] = row[m].second;
      c.dist[static_cast<std::size_t>(i) * k + m] = row[m].first;
    }
  }
  return c;
}

// Candidates from a uniform grid over the coordinates: the K nearest in plain Euclidean
// distance (exact for the Euclidean-type metrics up to rounding ties, an approximation for
// GEO), then ordered by the instance's own distance.
Candidates GridCandidates(const Instance& inst, int k) {
  const int n = inst.size();
  const Points3& pts = inst.points();
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 ext = hi - lo;
  int active = 0;
  double volume = 1;
  for (int a = 0; a < 3; ++a) {
    if (ext[a] > 0) {
      ++active;
      volume *= ext[a];
    }
  }
  // About two points per cell.
  const double h = active == 0 ? 1.0 : std::pow(volume / (0.5 * n), 1.0 / active);
  int cells[3];
  double width[3];
  for (int a = 0; a < 3; ++a) {
    cells[a] = ext[a] > 0 ? std::clamp(static_cast<int>(ext[a] / h) + 1, 1, 1 << 20) : 1;
    width[a] = ext[a] > 0 ? ext[a] / cells[a] : 1.0;
  }
  double min_width = 0;
  for (int a = 0; a < 3; ++a) {
    if (cells[a] > 1) min_width = min_width == 0 ? width[a] : std::min(min_width, width[a]);
  }
  auto cell_of = [&](const Vec3& p, int a) {
    if (cells[a] == 1) return 0;
    return std::clamp(static_cast<int>((p[a] - lo[a]) / width[a]), 0, cells[a] - 1);
  };
  const std::size_t ncells = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];
  std::vector<int> start(ncells + 1, 0), members(n);
  std::vector<std::size_t> cell_index(n);
  for (int i = 0; i < n; ++i) {
    const Vec3& p = pts[i];
    cell_index[i] = (static_cast<std::size_t>(cell_of(p, 2)) * cells[1] + cell_of(p, 1)) *
                        cells[0] + cell_of(p, 0);
    ++start[cell_index[i] + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) members[fill[cell_index[i]]++] = i;
  }

  Candidates out;
  out.k = k;
  out.node.resize(static_cast<std::size_t>(n) * k);
  out.dist.resize(out.node.size());
  std::vector<std::pair<double, int>> found;
  for (int i = 0; i < n; ++i) {
    const Vec3& p = pts[i];
    const int ci[3] = {cell_of(p, 0), cell_of(p, 1), cell_of(p, 2)};
    found.clear();
    for (int r = 0;; ++r) {
      bool covers_all = true;
      int lo_c[3], hi_c[3];
      for (int a = 0; a < 3; ++a) {
        lo_c[a] = std::max(0, ci[a] - r);
        hi_c[a] = std::min(cells[a] - 1, ci[a] + r);
        if (lo_c[a] > 0 || hi_c[a] < cells[a] - 1) covers_all = false;
      }
      for (int z = lo_c[2]; z <= hi_c[2]; ++z) {
        for (int y = lo_c[1]; y <= hi_c[1]; ++y) {
          for (int x = lo_c[0]; x <= hi_c[0]; ++x) {
            const int cheb =
                std::max({std::abs(x - ci[0]), std::abs(y - ci[1]), std::abs(z - ci[2])});
            if (cheb != r) continue;  // only the shell at distance r
            const std::size_t c = (static_cast<std::size_t>(z) * cells[1] + y) * cells[0] + x;
            for (int m = start[c]; m < start[c + 1]; ++m) {
              const int j = members[m];
              if (j != i) found.emplace_back((pts[j] - p).squaredNorm(), j);
            }
          }
        }
      }
      if (covers_all) break;
      // Points outside the cube of radius r are at least r * min_width away.
      if (static_cast<int>(found.size()) >= k) {
        std::nth_element(found.begin(), found.begin() + (k - 1), found.end());
        const double kth = found[k - 1].first;
        const double reach = r * min_width;
        if (kth <= reach * reach) break;
      }
    }
    std::partial_sort(found.begin(), found.begin() + k, found.end());
    for (int m = 0; m < k; ++m) found[m].first = inst(i, found[m].second);
    std::sort(found.begin(), found.begin() + k);
    for (int m = 0; m < k; ++m) {
      out.node[static_cast<std::size_t>(i) * k + m] = found[m].second;
      out.dist[static_cast<std::size_t>(i) * k + m] = found[m].first;
    }
  }
  return out;
}

Candidates BuildCandidates(const Instance& inst, int k) {
  if (inst.size() > kBruteForceLimit && !inst.points().empty()) return GridCandidates(inst, k);
  return BruteForceCandidates(inst, k);
}

// Nearest neighbour from `first`: the nearest unvisited candidate, or a scan of the
// unvisited nodes when every candidate is visited (ties by the lower index).
std::vector<int> NearestNeighbourTour(const Instance& inst, const Candidates& cand, int first) {
  const int n = inst.size();
  std::vector<int> unvisited(n), where(n);
  std::iota(unvisited.begin(), unvisited.end(), 0);
  std::iota(where.begin(), where.end(), 0);
  auto remove = [&](int v) {
    const int w = where[v];
    const int last = unvisited.back();
    unvisited[w] = last;
    where[last] = w;
    unvisited.pop_back();
    where[v] = -1;
  };
  std::vector<int> tour;
  tour.reserve(n);
  int cur = first;
  remove(cur);
  tour.push_back(cur);
  while (!unvisited.empty()) {
    int next = -1;
    const std::size_t row = static_cast<std::size_t>(cur) * cand.k;
    for (int m = 0; m < cand.k; ++m) {
      if (where[cand.node[row + m]] >= 0) {
        next = cand.node[row + m];
        break;
      }
    }
    if (next < 0) {
      double best = 0;
      for (int v : unvisited) {
        const double dv = inst(cur, v);
        if (next < 0 || dv < best || (dv == best && v < next)) {
          best = dv;
          next = v;
        }
      }
    }
    remove(next);
    tour.push_back(next);
    cur = next;
  }
  return tour;
}

// The array tour and the local search on it.
class Optimiser {
 public:
  Optimiser(const Instance& inst, const Candidates& cand, const std::vector<int>& tour)
      : inst_(inst), cand_(cand), n_(inst.size()), tour_(tour), pos_(n_), queue_(n_),
        queued_(n_, 0) {
    for (int i = 0; i < n_; ++i) pos_[tour_[i]] = i;
    double len = 0;
    for (int i = 0; i < n_; ++i) len += D(tour_[i], tour_[i + 1 == n_ ? 0 : i + 1]);
    eps_ = n_ > 0 ? 1e-9 * len / n_ : 0.0;
  }

  const std::vector<int>& tour() const { return tour_; }
  void SetTour(const std::vector<int>& t) {
    tour_ = t;
    for (int i = 0; i < n_; ++i) pos_[tour_[i]] = i;
  }

  void Push(int v) {
    if (queued_[v]) return;
    queued_[v] = 1;
    int tail = head_ + count_;
    if (tail >= n_) tail -= n_;
    queue_[tail] = v;
    ++count_;
  }
  void PushAll() {
    for (int v : tour_) Push(v);
  }

  // Processes the queue of active nodes until no improving move is left (or the deadline
  // expires, checked every 256 nodes). Returns the total change in length (<= 0).
  double Descend(const Deadline* deadline) {
    double total = 0;
    long long popped = 0;
    while (count_ > 0) {
      if (deadline != nullptr && (++popped & 255) == 0 && deadline->Expired()) {
        ClearQueue();
        break;
      }
      const int a = queue_[head_];
      head_ = head_ + 1 == n_ ? 0 : head_ + 1;
      --count_;
      queued_[a] = 0;
      double delta = TryTwoOpt(a);
      if (delta == 0) delta = TryOrOpt(a);
      total += delta;
    }
    return total;
  }

  // Segment double bridge: A B C D -> A C B D with B and C short adjacent segments at a
  // random place. Returns the change in length; pushes the six end nodes.
  double Kick(Rng& rng) {
    // l1 + l2 <= n / 2, so no reversal below takes the complement and positions stay put.
    const int max_len = std::max(1, std::min(kMaxKickSegment, n_ / 4));
    const int i = static_cast<int>(rng.Below(static_cast<std::uint64_t>(n_)));
    const int l1 = 1 + static_cast<int>(rng.Below(static_cast<std::uint64_t>(max_len)));
    const int l2 = 1 + static_cast<int>(rng.Below(static_cast<std::uint64_t>(max_len)));
    auto at = [&](int k) { return tour_[(i + k) % n_]; };
    const int a = at(0), b1 = at(1), bl = at(l1), c1 = at(l1 + 1), cl = at(l1 + l2),
              d1 = at(l1 + l2 + 1);
    const double delta = D(a, c1) + D(cl, b1) + D(bl, d1) - D(a, b1) - D(bl, c1) - D(cl, d1);
    const int p = (i + 1) % n_;
    Reverse(p, (i + l1 + l2) % n_);  // a cl..c1 bl..b1 d1
    Reverse(p, (i + l2) % n_);       // a c1..cl bl..b1 d1
    Reverse((i + l2 + 1) % n_, (i + l1 + l2) % n_);  // a c1..cl b1..bl d1
    for (int v : {a, b1, bl, c1, cl, d1}) Push(v);
    return delta;
  }

  // The reversal journal since the last ClearLog, for undoing a rejected kick.
  void ClearLog() { log_.clear(); }
  void Undo() {
    for (auto it = log_.rbegin(); it != log_.rend(); ++it) ReverseRaw(it->first, it->second);
  }
  void Redo() {
    for (const auto& r : log_) ReverseRaw(r.first, r.second);
  }

  double Length() const {
    double len = 0;
    for (int i = 0; i < n_; ++i) len += D(tour_[i], tour_[i + 1 == n_ ? 0 : i + 1]);
    return len;
  }
  double eps() const { return eps_; }

 private:
  double D(int a, int b) const { return inst_(a, b); }
  int Next(int v) const {
    const int p = pos_[v] + 1;
    return tour_[p == n_ ? 0 : p];
  }
  int Prev(int v) const {
    const int p = pos_[v];
    return tour_[p == 0 ? n_ - 1 : p - 1];
  }
  void ClearQueue() {
    while (count_ > 0) {
      queued_[queue_[head_]] = 0;
      head_ = head_ + 1 == n_ ? 0 : head_ + 1;
      --count_;
    }
  }

  // Reverses the tour positions i..j (cyclically, going forward from i).
  void ReverseRaw(int i, int j) {
    int len = j - i;
    if (len < 0) len += n_;
    len += 1;
    for (int s = len / 2; s > 0; --s) {
      const int vi = tour_[i], vj = tour_[j];
      tour_[i] = vj;
      pos_[vj] = i;
      tour_[j] = vi;
      pos_[vi] = j;
      i = i + 1 == n_ ? 0 : i + 1;
      j = j == 0 ? n_ - 1 : j - 1;
    }
  }
  // The same cyclic tour as reversing i..j: reverses the shorter of i..j and its complement.
  void Reverse(int i, int j) {
    int len = j - i;
    if (len < 0) len += n_;
    len += 1;
    if (2 * len > n_) {
      const int ni = j + 1 == n_ ? 0 : j + 1;
      const int nj = i == 0 ? n_ - 1 : i - 1;
      i = ni;
      j = nj;
    }
    log_.emplace_back(i, j);
    ReverseRaw(i, j);
  }
  // Replaces the edges (a, b) and (c, d) by (a, c) and (b, d). The two edges must point the
  // same way round the tour: b = Next(a) and d = Next(c), or b = Prev(a) and d = Prev(c).
  void Make2(int a, int b, int c, int d) {
    if (Next(a) == b) {
      Reverse(pos_[b], pos_[c]);
    } else {
      Reverse(pos_[a], pos_[d]);
    }
  }

  // First improving 2-opt move with a new edge (a, c), c a candidate of a.
  double TryTwoOpt(int a) {
    const std::size_t row = static_cast<std::size_t>(a) * cand_.k;
    for (int dir = 0; dir < 2; ++dir) {
      const int b = dir == 0 ? Next(a) : Prev(a);
      const double dab = D(a, b);
      for (int m = 0; m < cand_.k; ++m) {
        const double dac = cand_.dist[row + m];
        if (dac >= dab - eps_) break;
        const int c = cand_.node[row + m];
        const int d = dir == 0 ? Next(c) : Prev(c);
        if (c == b || d == a) continue;
        const double delta = dac + D(b, d) - dab - D(c, d);
        if (delta < -eps_) {
          Make2(a, b, c, d);
          Push(a);
          Push(b);
          Push(c);
          Push(d);
          return delta;
        }
      }
    }
    return 0;
  }

  // First improving Or-opt move of a segment of 1..3 nodes ending at a, reinserted (either
  // way round) next to a candidate of one of its ends.
  double TryOrOpt(int a) {
    const int max_len = std::min(kMaxSegment, n_ - 3);
    for (int len = 1; len <= max_len; ++len) {
      for (int side = 0; side < (len == 1 ? 1 : 2); ++side) {
        int s1 = a, s2 = a;
        for (int k = 1; k < len; ++k) {
          if (side == 0) {
            s2 = Next(s2);
          } else {
            s1 = Prev(s1);
          }
        }
        const int mid = len == 3 ? Next(s1) : -1;
        const int p = Prev(s1), n2 = Next(s2);
        const double g0 = D(p, s1) + D(s2, n2) - D(p, n2);
        if (g0 <= eps_) continue;
        for (int end = 0; end < (len == 1 ? 1 : 2); ++end) {
          const int e = end == 0 ? s1 : s2;
          const std::size_t row = static_cast<std::size_t>(e) * cand_.k;
          for (int m = 0; m < cand_.k; ++m) {
            if (cand_.dist[row + m] >= g0 - eps_) break;
            const int c = cand_.node[row + m];
            if (c == s1 || c == s2 || c == mid) continue;
            for (int w = 0; w < 2; ++w) {
              const int u = w == 0 ? c : Prev(c);
              const int v = w == 0 ? Next(c) : c;
              if (u == s2 || v == s1) continue;  // the edge touches the segment
              const bool forward = (e == s1) == (w == 0);  // u s1..s2 v, else u s2..s1 v
              const double add = forward ? D(u, s1) + D(s2, v) : D(u, s2) + D(s1, v);
              const double delta = add - D(u, v) - g0;
              if (delta < -eps_) {
                MoveSegment(s1, s2, p, n2, u, v, forward);
                return delta;
              }
            }
          }
        }
      }
    }
    return 0;
  }

  // Moves the segment s1..s2 (p before it, n2 after it) into the edge (u, v), as
  // u s1..s2 v when forward, else u s2..s1 v; done as two or three 2-opt moves.
  void MoveSegment(int s1, int s2, int p, int n2, int u, int v, bool forward) {
    for (int x : {s1, s2, p, n2, u, v}) Push(x);
    if (forward) {
      Make2(p, s1, s2, n2);  // p s2..s1 n2
      std::swap(s1, s2);
    }
    // Now p s1..s2 n2 ... u v ...; make it p n2 ... u s2..s1 v.
    if (v == p) {
      Make2(n2, s2, p, u);
    } else if (u == n2) {
      Make2(p, s1, n2, v);
    } else {
      Make2(p, s1, u, v);   // p u ... n2 s2..s1 v
      Make2(p, u, n2, s2);  // p n2 ... u s2..s1 v
    }
  }

  const Instance& inst_;
  const Candidates& cand_;
  int n_;
  std::vector<int> tour_, pos_;
  std::vector<int> queue_;  // ring buffer of active nodes
  std::vector<char> queued_;
  int head_ = 0, count_ = 0;
  std::vector<std::pair<int, int>> log_;
  double eps_ = 0;
};

bool IsPermutation(const std::vector<int>& tour, int n) {
  if (static_cast<int>(tour.size()) != n) return false;
  std::vector<char> seen(n, 0);
  for (int v : tour) {
    if (v < 0 || v >= n || seen[v]) return false;
    seen[v] = 1;
  }
  return true;
}

// ImproveTour, with the nearest-neighbour start node for an empty tour.
double Improve(const Instance& inst, std::vector<int>& tour, const LocalSearchParams& p,
               int nn_first, long long* iterations, bool* timed_out) {
  const Deadline deadline(p.time_limit);
  const int n = inst.size();
  long long kicks = 0;
  bool out_of_time = false;
  if (iterations != nullptr) *iterations = 0;
  if (timed_out != nullptr) *timed_out = false;
  if (n == 0) {
    if (!tour.empty()) throw std::invalid_argument("ImproveTour: tour for an empty instance");
    return 0;
  }
  if (!tour.empty() && !IsPermutation(tour, n)) {
    throw std::invalid_argument("ImproveTour: the tour is not a permutation of 0.." +
                                std::to_string(n - 1));
  }
  if (n <= 3) {  // every tour is the same
    if (tour.empty()) {
      tour.resize(n);
      std::iota(tour.begin(), tour.end(), 0);
    }
    double len = 0;
    for (int i = 0; i < n; ++i) len += inst(tour[i], tour[(i + 1) % n]);
    return len;
  }
  const int k = std::clamp(p.neighbours, 1, n - 1);
  const Candidates cand = BuildCandidates(inst, k);
  if (tour.empty()) tour = NearestNeighbourTour(inst, cand, std::clamp(nn_first, 0, n - 1));

  Optimiser opt(inst, cand, tour);
  opt.PushAll();
  opt.Descend(&deadline);
  out_of_time = deadline.Expired();

  if (p.perturb && n >= 8 && !out_of_time) {
    long long budget = p.max_kicks;
    if (budget < 0 && p.time_limit <= 0) budget = kDefaultKicksPerNode * n;
    Rng rng(p.seed);
    const double eps = opt.eps();
    static const double thr_f = std::getenv("LS_THR") ? std::atof(std::getenv("LS_THR")) : 0.0;
    double cur = opt.Length(), best = cur;
    std::vector<int> best_tour;
    bool best_is_current = true;
    while (budget < 0 || kicks < budget) {
      if ((kicks & 15) == 0 && deadline.Expired()) {
        out_of_time = true;
        break;
      }
      ++kicks;
      opt.ClearLog();
      double delta = opt.Kick(rng);
      delta += opt.Descend(nullptr);
      const double next = cur + delta;
      if (next < best - eps) {
        best = next;
        cur = next;
        best_is_current = true;
      } else if (delta <= eps || next < best + thr_f * best / n) {
        if (best_is_current && next > best + eps) {
          opt.Undo();
          best_tour = opt.tour();
          opt.Redo();
          best_is_current = false;
        }
        cur = next;
        if (next <= best + eps) best_is_current = true;
      } else {
        opt.Undo();
      }
    }
    if (!best_is_current) opt.SetTour(best_tour);
  }
  tour = opt.tour();
  if (iterations != nullptr) *iterations = kicks;
  if (timed_out != nullptr) *timed_out = out_of_time;
  return opt.Length();
}

}  // namespace

double ImproveTour(const Instance& inst, std::vector<int>& tour, const LocalSearchParams& p,
                   long long* iterations, bool* timed_out) {
  return Improve(inst, tour, p, 0, iterations, timed_out);
}

Result LocalSearch::Solve(const Problem& problem, const Options& options) const {
  const Stopwatch watch;
  const char* method = perturb_ ? "local_search" : "two_opt";
  Result r;
  if (!CheckInput(problem, options, method, &r)) return r;
  r.summary.method = method;
  const int n = problem.size();
  LocalSearchParams p;
  p.perturb = perturb_;
  p.seed = options.seed;
  p.time_limit = options.time_limit;
  long long kicks = 0;
  bool timed_out = false;
  try {
    if (problem.closed) {
      std::vector<int> tour;
      if (n <= 3) {
        tour.resize(n);
        std::iota(tour.begin(), tour.end(), 0);
      } else {
        Improve(*problem.instance, tour, p, problem.start, &kicks, &timed_out);
      }
      r.order = RotateToStart(std::move(tour), problem.start);
    } else if (n <= 2) {
      r.order = {problem.start};
      if (n == 2) r.order.push_back(1 - problem.start);
    } else {
      const DummyReduction red = ReduceOpenPathToTour(problem);
      if (p.time_limit > 0) p.time_limit = std::max(1e-3, p.time_limit - watch.Seconds());
      std::vector<int> tour;
      Improve(red.instance, tour, p, n, &kicks, &timed_out);
      r.order = PathFromDummyTour(problem, tour);
    }
  } catch (const std::exception& e) {  // e.g. std::bad_alloc for the reduction's matrix
    r.order.clear();
    r.summary.termination = Termination::kFailed;
    r.summary.message = std::string("local search failed: ") + e.what();
    r.summary.seconds = watch.Seconds();
    return r;
  }
  r.length = TourLength(problem, r.order);
  r.summary.termination = timed_out ? Termination::kTimeLimit : Termination::kFeasible;
  r.summary.optimal = false;
  r.summary.lower_bound = -1;
  r.summary.iterations = kicks;
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::tour
