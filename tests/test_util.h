// Helpers shared by the test suites.
#pragma once

#include <cstdlib>
#include <memory>
#include <string>

#include "algorithms/core/rng.h"
#include "algorithms/tour/problem.h"

namespace castbench::testing {

// ../shared/data beside the project (or $CASTBENCH_DATA).
inline std::string DataDir() {
  if (const char* env = std::getenv("CASTBENCH_DATA")) return env;
  return CASTBENCH_SHARED_DATA;
}

inline tour::Problem RandomProblem(int n, std::uint64_t seed, bool closed, int dims = 2) {
  Rng rng(seed);
  Points3 pts;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Uniform(0, 600), y = rng.Uniform(0, 450);
    const double z = dims == 3 ? rng.Uniform(0, 200) : 0.0;
    pts.emplace_back(x, y, z);
  }
  tour::Problem p;
  p.instance = std::make_shared<tour::Instance>(
      tour::Instance::FromPoints(pts, tour::Metric::kEuclidean, "random"));
  p.closed = closed;
  p.start = n > 0 ? static_cast<int>(seed % static_cast<std::uint64_t>(n)) : 0;
  return p;
}

}  // namespace castbench::testing
