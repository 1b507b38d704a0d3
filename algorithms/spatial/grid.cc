#include "algorithms/spatial/grid.h"

#include <algorithm>
#include <limits>

namespace castbench::spatial {

Grid::Grid(const Points3& points, double cell, const std::vector<std::uint8_t>* mask)
    : points_(&points), cell_(cell > 0 && std::isfinite(cell) ? cell : 1.0) {
  const std::size_t n = points.size();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::size_t stored = 0;
  auto use = [&](std::size_t i) {
    return points[i].allFinite() && (mask == nullptr || (*mask)[i] != 0);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!use(i)) continue;
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
    ++stored;
  }
  if (stored == 0) {
    start_.assign(2, 0);
    return;
  }
  origin_ = lo;
  const Vec3 ext = hi - lo;
  for (;;) {
    nx_ = static_cast<int>(ext.x() / cell_) + 1;
    ny_ = static_cast<int>(ext.y() / cell_) + 1;
    nz_ = static_cast<int>(ext.z() / cell_) + 1;
    const double total = static_cast<double>(nx_) * ny_ * nz_;
    if (total <= static_cast<double>(kMaxCells)) break;
    cell_ *= std::cbrt(total / static_cast<double>(kMaxCells)) * 1.01;
  }
  const std::size_t nc = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::vector<std::uint32_t> key(n, 0);
  start_.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!use(i)) continue;
    int x, y, z;
    CellOf(points[i], &x, &y, &z);
    key[i] = static_cast<std::uint32_t>((static_cast<std::size_t>(z) * ny_ + y) * nx_ + x);
    ++start_[key[i] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  order_.resize(stored);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (use(i)) order_[fill[key[i]]++] = static_cast<int>(i);
}

double EstimateSpacing(const Points3& points, int samples) {
  std::vector<std::size_t> finite;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) finite.push_back(i);
  if (finite.size() < 2) return 0;
  // Pilot cell: the bounding box's extent over sqrt(n) (a surface sampled n times).
  Vec3 lo = points[finite[0]], hi = lo;
  for (auto i : finite) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  double cell = (hi - lo).norm() / std::sqrt(static_cast<double>(finite.size()));
  if (!(cell > 0)) return 0;
  const Grid grid(points, cell);
  const std::size_t m = std::min<std::size_t>(finite.size(), static_cast<std::size_t>(samples));
  std::vector<double> nn;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t i = finite[s * finite.size() / m];
    double best = std::numeric_limits<double>::infinity();
    for (double r = cell; r < 64 * cell && !std::isfinite(best); r *= 2) {
      grid.ForEachInBox(points[i], r, [&](int j) {
        if (static_cast<std::size_t>(j) != i) {
          const double d = (points[j] - points[i]).norm();
          if (d > 0 && d < best) best = d;
        }
        return true;
      });
      if (best > r) best = std::numeric_limits<double>::infinity();  // may miss a closer one
    }
    if (std::isfinite(best)) nn.push_back(best);
  }
  if (nn.empty()) return 0;
  std::nth_element(nn.begin(), nn.begin() + nn.size() / 2, nn.end());
  return nn[nn.size() / 2];
}

}  // namespace castbench::spatial
