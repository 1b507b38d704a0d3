// A hand-made planar sampling for the filter, boundary and hole tests: a square grid of
// spacing h on the plane z = z0 over [-L, L]^2, minus a disc (the hole) of radius R at the
// origin, optional Gaussian noise and jitter, optional outliers far off the plane.
#pragma once

#include <cmath>
#include <vector>

#include "algorithms/core/rng.h"
#include "algorithms/core/types.h"

namespace castbench::testing {

struct PlateSample {
  Points3 points;
  std::vector<int> surface;    // -1 for outliers
  std::vector<int> near_edge;  // 1 within `edge` of the hole or the border
};

inline PlateSample SamplePlate(double L, double h, double R, double noise, double jitter,
                               int outliers, std::uint64_t seed, double edge = 0) {
  PlateSample s;
  Rng rng(seed);
  const int n = static_cast<int>(std::floor(2 * L / h));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      double x = -L + i * h + jitter * rng.Uniform(-0.5, 0.5) * h;
      double y = -L + j * h + jitter * rng.Uniform(-0.5, 0.5) * h;
      const double rho = std::hypot(x, y);
      if (rho < R) continue;
      s.points.emplace_back(x, y, 5.0 + noise * rng.Normal());
      s.surface.push_back(0);
      const double d_edge = std::min({rho - R, L - std::abs(x), L - std::abs(y)});
      s.near_edge.push_back(d_edge < edge ? 1 : 0);
    }
  for (int k = 0; k < outliers; ++k) {
    s.points.emplace_back(rng.Uniform(-L, L), rng.Uniform(-L, L), 5.0 + rng.Uniform(3, 10));
    s.surface.push_back(-1);
    s.near_edge.push_back(0);
  }
  return s;
}

}  // namespace castbench::testing
