// Deterministic data parallelism over an index range with std::thread: [0, n) is cut into
// `threads` contiguous blocks, each written by one thread, so results indexed by point never
// depend on the thread count.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace castbench::spatial {

inline int ResolveThreads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(std::min(hw, 8u));
}

// Calls fn(begin, end) on disjoint blocks covering [0, n).
template <typename F>
void ParallelFor(std::size_t n, int threads, F&& fn) {
  const std::size_t t = static_cast<std::size_t>(ResolveThreads(threads));
  if (t <= 1 || n < 4096) {
    fn(std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t block = (n + t - 1) / t;
  for (std::size_t b = 0; b < t; ++b) {
    const std::size_t lo = b * block, hi = std::min(n, lo + block);
    if (lo >= hi) break;
    pool.emplace_back([&fn, lo, hi] { fn(lo, hi); });
  }
  for (auto& th : pool) th.join();
}

}  // namespace castbench::spatial
