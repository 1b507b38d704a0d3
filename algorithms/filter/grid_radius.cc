#include <algorithm>
#include <cmath>

#include "algorithms/filter/methods.h"
#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::filter {

namespace {

// The `need` nearest stored points of points[i] (itself excluded) within `radius`, as
// (squared distance, index) sorted nearest first; fewer if fewer lie within the radius.
void Nearest(const Points3& points, const spatial::Grid& grid, std::size_t i, double radius,
             int need, std::vector<std::pair<double, int>>* out) {
  out->clear();
  const double r2 = radius * radius;
  grid.ForEachInBox(points[i], radius, [&](int j) {
    if (static_cast<std::size_t>(j) == i) return true;
    const double d2 = (points[j] - points[i]).squaredNorm();
    if (d2 > r2) return true;
    const std::pair<double, int> e(d2, j);
    if (static_cast<int>(out->size()) < need) {
      out->push_back(e);
      std::push_heap(out->begin(), out->end());
    } else if (e < out->front()) {
      std::pop_heap(out->begin(), out->end());
      out->back() = e;
      std::push_heap(out->begin(), out->end());
    }
    return true;
  });
  std::sort_heap(out->begin(), out->end());
}

// A second chance for the points the count drops (see filter.h, density_ratio): the distance
// d to a point's need-th nearest neighbour (within max_radius_factor x R), against the median
// of the same distance at those neighbours. On a surface sampled sparsely (a steep view
// spreads a lattice's rows apart; a far part of the image) every point has a large d and its
// neighbours alike; an outlier off the surface has d about its offset, its neighbours on the
// surface a small one.
void SecondChance(const Points3& points, const std::vector<std::uint8_t>& finite,
                  const spatial::Grid& grid, double R, int need, const Options& options,
                  Result* r) {
  std::vector<std::size_t> sparse;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (finite[i] && !r->keep[i]) sparse.push_back(i);
  if (sparse.empty()) return;
  const double reach = options.max_radius_factor * R;
  const std::size_t m = static_cast<std::size_t>(need);
  // Pass 1: the sparse points' neighbours and need-th distances (-1: fewer within reach).
  std::vector<int> nbr(sparse.size() * m, -1);
  std::vector<double> dist(points.size(), -1);
  spatial::ParallelFor(sparse.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<std::pair<double, int>> q;
    for (std::size_t s = lo; s < hi; ++s) {
      Nearest(points, grid, sparse[s], reach, need, &q);
      if (q.size() < m) continue;
      dist[sparse[s]] = std::sqrt(q.back().first);
      for (std::size_t t = 0; t < m; ++t) nbr[s * m + t] = q[t].second;
    }
  });
  // Pass 2: the same distance at their kept neighbours (within R: they have need there).
  std::vector<std::uint8_t> want(points.size(), 0);
  for (int j : nbr)
    if (j >= 0 && r->keep[j]) want[j] = 1;
  std::vector<std::size_t> dense;
  for (std::size_t j = 0; j < points.size(); ++j)
    if (want[j]) dense.push_back(j);
  spatial::ParallelFor(dense.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<std::pair<double, int>> q;
    for (std::size_t s = lo; s < hi; ++s) {
      Nearest(points, grid, dense[s], R, need, &q);
      if (q.size() == m) dist[dense[s]] = std::sqrt(q.back().first);
    }
  });
  // Pass 3: the ratio test, against the distances of pass 1 and 2 only (so the order of
  // points does not matter).
  std::vector<std::uint8_t> rescue(sparse.size(), 0);
  spatial::ParallelFor(sparse.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<double> d;
    for (std::size_t s = lo; s < hi; ++s) {
      const double di = dist[sparse[s]];
      if (di < 0) continue;  // fewer than need neighbours within reach
      d.clear();
      for (std::size_t t = 0; t < m; ++t) {
        const int j = nbr[s * m + t];
        if (j >= 0 && dist[j] >= 0) d.push_back(dist[j]);
      }
      if (d.size() * 2 <= m) continue;  // most neighbours are isolated themselves
      std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
      rescue[s] = di <= options.density_ratio * d[d.size() / 2] ? 1 : 0;
    }
  });
  for (std::size_t s = 0; s < sparse.size(); ++s)
    if (rescue[s]) {
      r->keep[sparse[s]] = 1;
      ++r->summary.rescued;
    }
}

}  // namespace

Result GridRadius::Apply(const Points3& points, const Options& options) const {
  Result r;
  if (!CheckInput(points, options, &r)) return r;
  r.keep = FiniteMask(points);
  // The upper quartile of the nearest-neighbour distances, not the median: where overlapping
  // views are spliced their samples interleave and the median falls to the overlap's spacing
  // (0.085 mm on the 4-view casting, 0.15 mm per view), which made R too small for the parts
  // one view covers and dropped 25 % of the casting's points; the upper quartile (0.17 mm)
  // stays near one view's spacing. On one view it is 1 % above the median on the flat
  // specimen and about 20 % above on an oblique view of the casting (a slightly more lenient
  // filter there).
  const double h = options.spacing > 0
                       ? options.spacing
                       : spatial::EstimateSpacing(points, 4096, 0.75, options.threads);
  r.summary.spacing = h;
  if (!(h > 0)) {
    Finish(&r);
    r.summary.message = "fewer than 2 distinct finite points: nothing to count";
    return r;
  }
  const double R = options.radius_factor * h, R2 = R * R;
  r.summary.radius = R;
  const spatial::Grid grid(points, R, nullptr, options.threads);
  const int need = options.min_neighbors;
  std::vector<std::uint8_t> keep = r.keep;
  spatial::ParallelFor(points.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      if (!keep[i]) continue;
      int count = 0;
      grid.ForEachInBox(points[i], R, [&](int j) {
        if (static_cast<std::size_t>(j) != i && (points[j] - points[i]).squaredNorm() <= R2)
          ++count;
        return count < need;
      });
      r.keep[i] = count >= need ? 1 : 0;
    }
  });
  if (options.density_ratio > 0 && need > 0) SecondChance(points, keep, grid, R, need, options, &r);
  Finish(&r);
  return r;
}

}  // namespace castbench::filter
