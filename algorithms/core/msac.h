// MSAC over minimal samples of three distinct points, shared by the circle and plane RANSAC
// fitters: each trial draws three distinct indices, `make(i, j, k, &model)` builds the model
// (false for a degenerate triple, which still counts as a trial), and every point scores its
// distance `distance(p, model)`: inliers (distance <= threshold) add d^2, the others t^2.
// The best model has the most inliers, ties broken by the lower cost; the trial budget shrinks
// adaptively to the number that draws an all-inlier triple with probability `confidence`,
// capped at `max_trials`. Deterministic for a given Rng state.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "algorithms/core/rng.h"

namespace castbench {

template <typename Model>
struct MsacBest {
  Model model{};
  int inliers = -1;  // < 3: no usable sample
  int trials = 0;
};

template <typename Model, typename Point, typename Make, typename Distance>
MsacBest<Model> Msac3(const std::vector<Point>& points, double threshold, int max_trials,
                      double confidence, Rng& rng, Make make, Distance distance) {
  MsacBest<Model> best;
  const std::size_t n = points.size();
  if (n < 3) return best;
  double best_cost = std::numeric_limits<double>::infinity();
  long needed = max_trials;
  int trials = 0;
  for (; trials < needed && trials < max_trials; ++trials) {
    const std::size_t i = rng.Below(n);
    std::size_t j = rng.Below(n - 1);
    if (j >= i) ++j;
    std::size_t k = rng.Below(n - 2);
    if (k >= std::min(i, j)) ++k;
    if (k >= std::max(i, j)) ++k;
    Model cand;
    if (!make(i, j, k, &cand)) continue;
    int count = 0;
    double cost = 0;
    for (const auto& p : points) {
      const double d = distance(p, cand);
      if (d <= threshold) {
        ++count;
        cost += d * d;
      } else {
        cost += threshold * threshold;
      }
    }
    if (count > best.inliers || (count == best.inliers && cost < best_cost)) {
      best.inliers = count;
      best_cost = cost;
      best.model = cand;
      const double w = static_cast<double>(count) / static_cast<double>(n);
      const double all_in = w * w * w;
      if (all_in >= 1.0) {
        needed = trials + 1;
      } else if (all_in > 0) {
        const double m = std::log(1 - confidence) / std::log1p(-all_in);
        needed = std::min<long>(max_trials, static_cast<long>(std::ceil(m)));
      }
    }
  }
  best.trials = trials;
  return best;
}

}  // namespace castbench
