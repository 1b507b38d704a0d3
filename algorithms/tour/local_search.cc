#include "algorithms/tour/local_search.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"

namespace castbench::tour {
namespace {

constexpr int kBruteForceLimit = 5000;  // brute-force candidate lists at most up to this size
constexpr int kMaxSegment = 3;          // Or-opt moves segments of 1..3 nodes
// The kick swaps two adjacent segments of 1..kShortKick nodes, or with probability
// kLongKickRate of 1..n/4 nodes: the short kicks refine, the rare long ones move whole
// regions (clusters) of the tour. Measured on TSPLIB (pr1002, dsj1000, gr666: mean gap after
// 2 s 0.37 % with short kicks only, 0.25 % with 1/20 long; 1/10 about the same, 1/5 worse).
constexpr int kShortKick = 50;
constexpr double kLongKickRate = 0.05;
// Automatic stall limit: stop after max(kStallMin, kStallPerNode n) kicks without a new best.
constexpr long long kStallMin = 20000;
constexpr long long kStallPerNode = 1000;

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

// A uniform grid over the coordinates (about two points per cell) for neighbour searches in
// plain Euclidean distance: exact for the Euclidean-type metrics up to rounding ties, an
// approximation for GEO. Points can be removed (for nearest neighbour).
class Grid {
 public:
  explicit Grid(const Points3& pts) : pts_(pts) {
    const int n = static_cast<int>(pts.size());
    Vec3 lo = pts[0], hi = pts[0];
    for (const Vec3& p : pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    lo_ = lo;
    const Vec3 ext = hi - lo;
    int active = 0;
    double volume = 1;
    for (int a = 0; a < 3; ++a) {
      if (ext[a] > 0) {
        ++active;
        volume *= ext[a];
      }
    }
    const double h = active == 0 ? 1.0 : std::pow(volume / (0.5 * n), 1.0 / active);
    for (int a = 0; a < 3; ++a) {
      cells_[a] = ext[a] > 0 ? std::clamp(static_cast<int>(ext[a] / h) + 1, 1, 1 << 20) : 1;
      width_[a] = ext[a] > 0 ? ext[a] / cells_[a] : 1.0;
      if (cells_[a] > 1) min_width_ = min_width_ == 0 ? width_[a] : std::min(min_width_, width_[a]);
    }
    const std::size_t ncells = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
    start_.assign(ncells + 1, 0);
    alive_.assign(ncells, 0);
    members_.resize(n);
    slot_.resize(n);
    std::vector<std::size_t> cell(n);
    for (int i = 0; i < n; ++i) {
      cell[i] = Index(CellOf(pts[i], 0), CellOf(pts[i], 1), CellOf(pts[i], 2));
      ++start_[cell[i] + 1];
    }
    for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
    for (int i = 0; i < n; ++i) {
      slot_[i] = start_[cell[i]] + alive_[cell[i]]++;
      members_[slot_[i]] = i;
    }
  }

  // Calls visit(j, squared distance) for the live points j != i in ever larger shells of
  // cells around i, until done(r) says that the points outside the cube of radius r, which
  // are at least r * min_width away, are not needed, or the grid is exhausted.
  template <typename Visit, typename Done>
  void Search(int i, Visit visit, Done done) const {
    const Vec3& p = pts_[i];
    const int ci[3] = {CellOf(p, 0), CellOf(p, 1), CellOf(p, 2)};
    for (int r = 0;; ++r) {
      bool covers_all = true;
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::max(0, ci[a] - r);
        hi[a] = std::min(cells_[a] - 1, ci[a] + r);
        if (lo[a] > 0 || hi[a] < cells_[a] - 1) covers_all = false;
      }
      auto scan = [&](int x, int y, int z) {
        const std::size_t c = Index(x, y, z);
        for (int m = start_[c], e = start_[c] + alive_[c]; m < e; ++m) {
          const int j = members_[m];
          if (j != i) visit(j, (pts_[j] - p).squaredNorm());
        }
      };
      for (int z = lo[2]; z <= hi[2]; ++z) {
        for (int y = lo[1]; y <= hi[1]; ++y) {
          if (std::abs(z - ci[2]) < r && std::abs(y - ci[1]) < r) {
            // Inside the cube in y and z: only the two ends of the row are on the shell.
            if (ci[0] - r >= 0) scan(ci[0] - r, y, z);
            if (ci[0] + r < cells_[0]) scan(ci[0] + r, y, z);
          } else {
            for (int x = lo[0]; x <= hi[0]; ++x) scan(x, y, z);
          }
        }
      }
      if (covers_all || done(r * min_width_)) return;
    }
  }

  void Remove(int i) {
    const std::size_t c = Index(CellOf(pts_[i], 0), CellOf(pts_[i], 1), CellOf(pts_[i], 2));
    const int last = start_[c] + --alive_[c];
    const int j = members_[last];
    members_[slot_[i]] = j;
    slot_[j] = slot_[i];
    members_[last] = i;
    slot_[i] = last;
  }

 private:
  int CellOf(const Vec3& p, int a) const {
    if (cells_[a] == 1) return 0;
    return std::clamp(static_cast<int>((p[a] - lo_[a]) / width_[a]), 0, cells_[a] - 1);
  }
  std::size_t Index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x;
  }

  const Points3& pts_;
  Vec3 lo_;
  int cells_[3] = {1, 1, 1};
  double width_[3] = {1, 1, 1};
  double min_width_ = 0;
  std::vector<int> start_, alive_, members_, slot_;
};

// Candidates from the grid: the K nearest in Euclidean distance, then ordered by the
// instance's own distance.
Candidates GridCandidates(const Instance& inst, const Grid& grid, int k) {
  const int n = inst.size();
  Candidates out;
  out.k = k;
  out.node.resize(static_cast<std::size_t>(n) * k);
  out.dist.resize(out.node.size());
  std::vector<std::pair<double, int>> found;
  for (int i = 0; i < n; ++i) {
    found.clear();
    grid.Search(
        i, [&](int j, double d2) { found.emplace_back(d2, j); },
        [&](double reach) {
          if (static_cast<int>(found.size()) < k) return false;
          std::nth_element(found.begin(), found.begin() + (k - 1), found.end());
          return found[k - 1].first <= reach * reach;
        });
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

// The grid is used for coordinate instances above kBruteForceLimit nodes, and from
// kGridLimit nodes for the metrics where it is exact (not GEO).
constexpr int kGridLimit = 1000;
bool UseGrid(const Instance& inst) {
  if (inst.points().empty()) return false;
  return inst.size() > kBruteForceLimit ||
         (inst.size() > kGridLimit && inst.metric() != Metric::kGeo);
}

// Nearest neighbour from `first`: the nearest unvisited candidate or, when every candidate is
// visited, the nearest unvisited node from the grid (if any) or a scan of the unvisited
// nodes (ties by the lower index).
std::vector<int> NearestNeighbourTour(const Instance& inst, const Candidates& cand, Grid* grid,
                                      int first) {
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
    if (grid != nullptr) grid->Remove(v);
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
    if (next < 0 && grid != nullptr) {
      double best = 0;
      grid->Search(
          cur,
          [&](int j, double d2) {
            if (next < 0 || d2 < best || (d2 == best && j < next)) {
              best = d2;
              next = j;
            }
          },
          [&](double reach) { return next >= 0 && best <= reach * reach; });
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
      : inst_(inst),
        cand_(cand),
        n_(inst.size()),
        tour_(tour),
        pos_(n_),
        queue_(n_),
        queued_(n_, 0) {
    SetTour(tour);
    eps_ = n_ > 0 ? 1e-9 * Length() / n_ : 0.0;
  }

  const std::vector<int>& tour() const { return tour_; }
  void SetTour(const std::vector<int>& t) {
    tour_ = t;
    edge_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      pos_[tour_[i]] = i;
      edge_[i] = D(tour_[i], tour_[i + 1 == n_ ? 0 : i + 1]);
    }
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

  // Segment double bridge: A B C D -> A C B D with B and C adjacent segments at a random
  // place. Returns the change in length; pushes the six end nodes.
  double Kick(Rng& rng) {
    // l1 + l2 <= n / 2, so no reversal below takes the complement and positions stay put.
    const int quarter = std::max(1, n_ / 4);
    const int max_len = rng.Uniform() < kLongKickRate ? quarter : std::min(kShortKick, quarter);
    const int i = static_cast<int>(rng.Below(static_cast<std::uint64_t>(n_)));
    const int l1 = 1 + static_cast<int>(rng.Below(static_cast<std::uint64_t>(max_len)));
    const int l2 = 1 + static_cast<int>(rng.Below(static_cast<std::uint64_t>(max_len)));
    auto at = [&](int k) { return tour_[(i + k) % n_]; };
    const int a = at(0), b1 = at(1), bl = at(l1), c1 = at(l1 + 1), cl = at(l1 + l2),
              d1 = at(l1 + l2 + 1);
    const double delta = D(a, c1) + D(cl, b1) + D(bl, d1) - D(a, b1) - D(bl, c1) - D(cl, d1);
    const int p = (i + 1) % n_;
    Reverse(p, (i + l1 + l2) % n_);                  // a cl..c1 bl..b1 d1
    Reverse(p, (i + l2) % n_);                       // a c1..cl bl..b1 d1
    Reverse((i + l2 + 1) % n_, (i + l1 + l2) % n_);  // a c1..cl b1..bl d1
    for (int v : {a, b1, bl, c1, cl, d1}) Push(v);
    return delta;
  }

  // The reversal journal since the last ClearLog, for undoing a rejected kick.
  void ClearLog() { log_.clear(); }
  void Undo() {
    for (auto it = log_.rbegin(); it != log_.rend(); ++it) ReverseRaw(it->first, it->second);
    log_.clear();
  }

  double Length() const { return std::accumulate(edge_.begin(), edge_.end(), 0.0); }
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
  double NextLen(int v) const { return edge_[pos_[v]]; }  // d(v, Next(v))
  double PrevLen(int v) const {                           // d(v, Prev(v))
    const int p = pos_[v];
    return edge_[p == 0 ? n_ - 1 : p - 1];
  }
  void ClearQueue() {
    while (count_ > 0) {
      queued_[queue_[head_]] = 0;
      head_ = head_ + 1 == n_ ? 0 : head_ + 1;
      --count_;
    }
  }

  // Reverses the tour positions i..j (cyclically, going forward from i), i..j at most half
  // the tour, and updates the edge lengths.
  void ReverseRaw(int i, int j) {
    int len = j - i;
    if (len < 0) len += n_;
    len += 1;
    const int before = i == 0 ? n_ - 1 : i - 1;
    // The edges inside the segment, edge_[i..j-1], come out in the reverse order.
    for (int s = (len - 1) / 2, x = i, y = j == 0 ? n_ - 1 : j - 1; s > 0; --s) {
      std::swap(edge_[x], edge_[y]);
      x = x + 1 == n_ ? 0 : x + 1;
      y = y == 0 ? n_ - 1 : y - 1;
    }
    const int after = j + 1 == n_ ? 0 : j + 1;
    edge_[before] = D(tour_[before], tour_[j]);
    edge_[j] = D(tour_[i], tour_[after]);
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
      const double dab = dir == 0 ? NextLen(a) : PrevLen(a);
      for (int m = 0; m < cand_.k; ++m) {
        const double dac = cand_.dist[row + m];
        if (dac >= dab - eps_) break;
        const int c = cand_.node[row + m];
        const int d = dir == 0 ? Next(c) : Prev(c);
        if (c == b || d == a) continue;
        const double delta = dac + D(b, d) - dab - (dir == 0 ? NextLen(c) : PrevLen(c));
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
        const double g0 = PrevLen(s1) + NextLen(s2) - D(p, n2);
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
              if (u == s2 || v == s1) continue;            // the edge touches the segment
              const bool forward = (e == s1) == (w == 0);  // u s1..s2 v, else u s2..s1 v
              const double add = forward ? D(u, s1) + D(s2, v) : D(u, s2) + D(s1, v);
              const double delta = add - NextLen(u) - g0;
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
  std::vector<double> edge_;  // edge_[i] = d(tour_[i], tour_[i + 1]), cyclically
  std::vector<int> queue_;    // ring buffer of active nodes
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
  std::unique_ptr<Grid> grid;
  if (UseGrid(inst)) grid = std::make_unique<Grid>(inst.points());
  const Candidates cand = grid ? GridCandidates(inst, *grid, k) : BruteForceCandidates(inst, k);
  if (tour.empty()) {
    tour = NearestNeighbourTour(inst, cand, grid.get(), std::clamp(nn_first, 0, n - 1));
  }
  grid.reset();

  Optimiser opt(inst, cand, tour);
  opt.PushAll();
  opt.Descend(&deadline);
  out_of_time = deadline.Expired();

  if (p.perturb && n >= 8 && !out_of_time) {
    long long stall = p.stall_kicks;
    if (stall == 0 || (stall < 0 && p.time_limit <= 0 && p.max_kicks < 0)) {
      stall = std::max(kStallMin, kStallPerNode * n);
    }
    Rng rng(p.seed);
    const double eps = opt.eps();
    long long last_improvement = 0;
    while (p.max_kicks < 0 || kicks < p.max_kicks) {
      if (stall > 0 && kicks - last_improvement >= stall) break;
      if ((kicks & 15) == 0 && deadline.Expired()) {
        out_of_time = true;
        break;
      }
      ++kicks;
      opt.ClearLog();
      double delta = opt.Kick(rng);
      delta += opt.Descend(nullptr);
      // Accept if not worse, so the current tour is always the best one. (Accepting slightly
      // worse tours, up to 0.02..0.2 of a mean edge above the best, measured no better.)
      if (delta > eps) {
        opt.Undo();
      } else if (delta < -eps) {
        last_improvement = kicks;
      }
    }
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
  p.max_kicks = options.max_iterations;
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
