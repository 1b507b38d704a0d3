#include "algorithms/tour/held_karp.h"

#include <sys/mman.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

#include "algorithms/core/timer.h"

namespace castbench::tour {

namespace {

// The DP table: uninitialised doubles, on 2 MB-aligned memory advised for transparent huge
// pages where Linux offers them, so the first touch of a 168 MB table costs a few hundred
// page faults instead of 40,000.
class Table {
 public:
  explicit Table(std::size_t count) {
    constexpr std::size_t kAlign = std::size_t{2} << 20;
    constexpr std::size_t kHugeFrom = std::size_t{64} << 20;  // small tables: plain new
    const std::size_t bytes = count * sizeof(double);
    if (bytes < kHugeFrom) {
      data_ = static_cast<double*>(std::malloc(std::max<std::size_t>(bytes, 1)));
    } else {
      data_ =
          static_cast<double*>(std::aligned_alloc(kAlign, (bytes + kAlign - 1) / kAlign * kAlign));
#ifdef MADV_HUGEPAGE
      if (data_ != nullptr) madvise(data_, bytes, MADV_HUGEPAGE);  // advice only
#endif
    }
    if (data_ == nullptr) throw std::bad_alloc();
  }
  ~Table() { std::free(data_); }
  Table(const Table&) = delete;
  Table& operator=(const Table&) = delete;
  double& operator[](std::size_t i) { return data_[i]; }
  const double& operator[](std::size_t i) const { return data_[i]; }

 private:
  double* data_ = nullptr;
};

}  // namespace

double HeldKarpTableBytes(int n) {
  const int m = std::max(0, n - 1);
  return std::ldexp(1.0, m) * m * static_cast<double>(sizeof(double));
}

Result HeldKarp::Solve(const Problem& problem, const Options& options) const {
  Result r;
  if (!CheckInput(problem, options, "held_karp", &r)) return r;
  r.summary.method = "held_karp";
  Stopwatch watch;
  const int n = problem.size();
  const int s = problem.start;
  const int m = n - 1;  // nodes other than the start, relabelled 0..m-1
  const double bytes = HeldKarpTableBytes(n);
  if (m > 30 || bytes > options.memory_limit_mb * 1024.0 * 1024.0) {
    r.summary.termination = Termination::kRefused;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "held_karp needs a table of 2^%d x %d doubles = %.1f MB for %d nodes, over "
                  "the limit of %.0f MB (raise memory_limit_mb, or use branch_bound)",
                  m, m, bytes / (1024.0 * 1024.0), n, options.memory_limit_mb);
    r.summary.message = buf;
    return r;
  }
  std::vector<int> node(m);
  for (int i = 0, k = 0; i < n; ++i)
    if (i != s) node[k++] = i;

  if (m == 0) {
    r.order = {s};
  } else {
    const std::size_t full = (std::size_t{1} << m) - 1;
    const double inf = std::numeric_limits<double>::infinity();
    // Uninitialised on purpose: the pull loop writes dp[mask][k] for every k in mask before
    // any read, and reads only entries with j in mask; skipping the fill saves a pass over
    // the whole table (168 MB at m = 20).
    Table dp((full + 1) * m);
    std::vector<double> d(static_cast<std::size_t>(m) * m);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) d[a * m + b] = problem.d(node[a], node[b]);
    for (int j = 0; j < m; ++j) dp[(std::size_t{1} << j) * m + j] = problem.d(s, node[j]);
    // Pull in increasing mask order: dp[mask][k] = min over j in mask\{k} of
    // dp[mask\{k}][j] + d(j, k). The row dp[mask\{k}] is contiguous, and the loops visit
    // only set bits, so the work is sum |S|^2 ~ 2^m m^2 / 4 cache-friendly updates.
    for (std::size_t mask = 1; mask <= full; ++mask) {
      if ((mask & (mask - 1)) == 0) continue;  // singletons are initialised
      double* out = &dp[mask * m];
      for (std::size_t ks = mask; ks != 0; ks &= ks - 1) {
        const int k = std::countr_zero(ks);
        const std::size_t prev = mask & ~(std::size_t{1} << k);
        const double* row = &dp[prev * m];
        double best_k = inf;
        for (std::size_t js = prev; js != 0; js &= js - 1) {
          const int j = std::countr_zero(js);
          best_k = std::min(best_k, row[j] + d[j * m + k]);
        }
        out[k] = best_k;
      }
    }
    // Best end node, with the closing leg for a closed tour.
    int end = 0;
    double best = inf;
    for (int j = 0; j < m; ++j) {
      const double c = dp[full * m + j] + (problem.closed ? problem.d(node[j], s) : 0.0);
      if (c < best) {
        best = c;
        end = j;
      }
    }
    // Walk back: the predecessor k of j in `mask` is one whose value plus the leg k->j is
    // exactly the stored value (it was stored as that sum).
    std::vector<int> rev;
    std::size_t mask = full;
    int j = end;
    while (true) {
      rev.push_back(node[j]);
      const std::size_t prev = mask & ~(std::size_t{1} << j);
      if (prev == 0) break;
      int pk = -1;
      for (int k = 0; k < m; ++k) {
        if (!(prev >> k & 1U)) continue;
        if (dp[prev * m + k] + d[k * m + j] == dp[mask * m + j]) {
          pk = k;
          break;
        }
      }
      if (pk < 0) {  // cannot happen with exact recomputation; report rather than guess
        r.summary.termination = Termination::kFailed;
        r.summary.message = "held_karp: table walk-back found no predecessor";
        return r;
      }
      mask = prev;
      j = pk;
    }
    r.order.push_back(s);
    r.order.insert(r.order.end(), rev.rbegin(), rev.rend());
  }
  r.length = TourLength(problem, r.order);
  r.summary.termination = Termination::kOptimal;
  r.summary.optimal = true;
  r.summary.lower_bound = r.length;
  r.summary.iterations = static_cast<long long>(std::ldexp(1.0, m));
  {
    char buf[128];
    std::snprintf(buf, sizeof buf, "table of 2^%d x %d doubles = %.1f MB", m, m,
                  bytes / (1024.0 * 1024.0));
    r.summary.message = buf;
  }
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::tour
