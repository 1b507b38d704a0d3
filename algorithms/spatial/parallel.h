// Deterministic data parallelism over an index range with std::thread: [0, n) is cut into
// contiguous chunks (about 32 per thread) that the threads take in turn from a shared counter,
// so uneven work (border points cost far more than interior ones, and they cluster) is
// balanced. fn must write only results indexed by its own range: then nothing depends on
// which thread ran which chunk, nor on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

#include "algorithms/core/threads.h"

namespace castbench::spatial {

// threads > 0 as given, 0: $CASTBENCH_THREADS or the cores (algorithms/core/threads.h).
inline int ResolveThreads(int threads) { return castbench::ResolveThreads(threads); }

// Calls fn(begin, end) on disjoint blocks covering [0, n); single-threaded below `min_items`
// (cheap items: points), so pass a small one for expensive items (tiles).
template <typename F>
void ParallelFor(std::size_t n, int threads, F&& fn, std::size_t min_items = 4096) {
  const std::size_t t = static_cast<std::size_t>(ResolveThreads(threads));
  if (t <= 1 || n < std::max<std::size_t>(min_items, 2)) {
    fn(std::size_t{0}, n);
    return;
  }
  const std::size_t chunk = std::max<std::size_t>(1, n / (32 * t));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t lo = next.fetch_add(chunk); lo < n; lo = next.fetch_add(chunk))
      fn(lo, std::min(n, lo + chunk));
  };
  std::vector<std::thread> pool;
  for (std::size_t b = 1; b < t; ++b) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
}

}  // namespace castbench::spatial
