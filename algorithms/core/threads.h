// How many worker threads a request for `threads` means, for every parallel stage (the
// spatial ParallelFor behind the boundary and filter methods, the depth camera of the scene
// generators). threads > 0 is used as given; 0 means $CASTBENCH_THREADS when set (a positive
// integer; anything else is an std::invalid_argument, exit 2 from the CLI), else the machine's
// cores, at most 8. Every parallel stage writes only results indexed by its own range, so the
// output is the same bytes for any count (tests/determinism_test.sh checks 1 against 2).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace castbench {

inline int ResolveThreads(int threads) {
  if (threads > 0) return threads;
  if (const char* env = std::getenv("CASTBENCH_THREADS"); env && *env) {
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (*end != '\0' || v < 1 || v > 1024) {
      throw std::invalid_argument("CASTBENCH_THREADS must be an integer in [1, 1024], found '" +
                                  std::string(env) + "'");
    }
    return static_cast<int>(v);
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(std::min(hw, 8u));
}

}  // namespace castbench
