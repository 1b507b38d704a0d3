#include "algorithms/spatial/grid.h"

#include <algorithm>
#include <limits>
#include <thread>

#include "algorithms/spatial/parallel.h"

namespace castbench::spatial {

namespace {

// Runs fn(t, begin, end) on `t_count` threads over contiguous blocks of [0, n), block t
// before block t + 1 (the caller's thread takes block 0).
template <typename F>
void InBlocks(std::size_t n, int t_count, F&& fn) {
  if (t_count <= 1) {
    fn(0, std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t T = static_cast<std::size_t>(t_count);
  for (std::size_t t = 1; t < T; ++t)
    pool.emplace_back([&, t] { fn(t, n * t / T, n * (t + 1) / T); });
  fn(0, std::size_t{0}, n / T);
  for (auto& th : pool) th.join();
}

}  // namespace

Grid::Grid(const Points3& points, double cell, const std::vector<std::uint8_t>* mask, int threads)
    : points_(&points), cell_(cell > 0 && std::isfinite(cell) ? cell : 1.0), col_cell_(cell_) {
  const std::size_t n = points.size();
  // Threads only for a cloud of kParallelPoints or more. Every pass below writes by block of
  // points or by range of columns, and each column is sorted by (cell, index), so the grid is
  // the same for any count.
  const int T = n >= kParallelPoints ? std::max(1, std::min(ResolveThreads(threads), 8)) : 1;
  auto use = [&](std::size_t i) {
    return points[i].allFinite() && (mask == nullptr || (*mask)[i] != 0);
  };
  std::vector<Vec3> los(T, Vec3::Constant(std::numeric_limits<double>::infinity())),
      his(T, Vec3::Constant(-std::numeric_limits<double>::infinity()));
  std::vector<std::size_t> counts(T, 0);
  InBlocks(n, T, [&](std::size_t t, std::size_t i0, std::size_t i1) {
    Vec3 lo = los[t], hi = his[t];
    std::size_t k = 0;
    for (std::size_t i = i0; i < i1; ++i) {
      if (!use(i)) continue;
      lo = lo.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
      ++k;
    }
    los[t] = lo;
    his[t] = hi;
    counts[t] = k;
  });
  Vec3 lo = los[0], hi = his[0];
  std::size_t stored = 0;
  for (int t = 0; t < T; ++t) {
    lo = lo.cwiseMin(los[t]);
    hi = hi.cwiseMax(his[t]);
    stored += counts[t];
  }
  if (stored == 0) {
    col_start_.assign(2, 0);
    return;
  }
  const Vec3 ext = hi - lo;
  // Columns over the two largest extents; the smallest is sorted within columns.
  int c = 0;
  for (int j = 1; j < 3; ++j)
    if (ext(j) < ext(c)) c = j;
  ax_ = {c == 0 ? 1 : 0, c == 2 ? 1 : 2, c};
  oa_ = lo(ax_[0]);
  ob_ = lo(ax_[1]);
  oc_ = lo(ax_[2]);
  for (;;) {
    na_ = static_cast<int>(ext(ax_[0]) / col_cell_) + 1;
    nb_ = static_cast<int>(ext(ax_[1]) / col_cell_) + 1;
    const double total = static_cast<double>(na_) * nb_;
    if (total <= static_cast<double>(kMaxColumns)) break;
    col_cell_ *= std::sqrt(total / static_cast<double>(kMaxColumns)) * 1.01;
  }
  const std::size_t ncol = static_cast<std::size_t>(na_) * nb_;
  // A point's column and its cell along the column (>= 0: the origin is the minimum),
  // computed in both passes below rather than stored (two arrays of n a pass apart).
  auto column = [&](const Vec3& p) {
    const int a = ClampCol(static_cast<int>(std::floor((p(ax_[0]) - oa_) / col_cell_)), na_);
    const int b = ClampCol(static_cast<int>(std::floor((p(ax_[1]) - ob_) / col_cell_)), nb_);
    return static_cast<std::size_t>(b) * na_ + a;
  };
  auto cell_along = [&](const Vec3& p) {
    return static_cast<std::uint32_t>(std::max(0.0, std::floor((p(ax_[2]) - oc_) / cell_)));
  };
  // Per block, its points' count per column; then each block's first slot per column: the
  // column's start plus the earlier blocks' counts, so a column lists its points by index.
  std::vector<std::vector<std::uint32_t>> fill(T, std::vector<std::uint32_t>(ncol, 0));
  InBlocks(n, T, [&](std::size_t t, std::size_t i0, std::size_t i1) {
    auto& f = fill[t];
    for (std::size_t i = i0; i < i1; ++i)
      if (use(i)) ++f[column(points[i])];
  });
  std::vector<std::uint32_t> start(ncol + 1, 0);
  for (std::size_t k = 0; k < ncol; ++k) {
    std::uint32_t at = start[k];
    for (int t = 0; t < T; ++t) {
      const std::uint32_t m = fill[t][k];
      fill[t][k] = at;
      at += m;
    }
    start[k + 1] = at;
  }
  // Per column, (cell along, index) packed in one key and sorted as one integer: the order by
  // cell, then index, without an indirect comparison.
  std::vector<std::uint64_t> packed(stored);
  InBlocks(n, T, [&](std::size_t t, std::size_t i0, std::size_t i1) {
    auto& f = fill[t];
    for (std::size_t i = i0; i < i1; ++i)
      if (use(i)) {
        const Vec3& p = points[i];
        packed[f[column(p)]++] = (static_cast<std::uint64_t>(cell_along(p)) << 32) | i;
      }
  });
  fill.clear();
  fill.shrink_to_fit();
  // The columns cut into T ranges of about equal points; each range's runs, then joined.
  std::vector<std::size_t> col_from(T + 1, ncol);
  col_from[0] = 0;
  for (int t = 1; t < T; ++t)
    col_from[t] = static_cast<std::size_t>(
        std::upper_bound(start.begin(), start.end(),
                         static_cast<std::uint32_t>(stored * static_cast<std::size_t>(t) / T)) -
        start.begin() - 1);
  order_.resize(stored);
  col_start_.assign(ncol + 1, 0);
  std::vector<std::vector<Run>> runs(T);
  std::vector<std::vector<std::uint32_t>> run_col(T);
  InBlocks(static_cast<std::size_t>(T), T, [&](std::size_t t, std::size_t, std::size_t) {
    auto& rt = runs[t];
    auto& ct = run_col[t];
    for (std::size_t col = col_from[t]; col < col_from[t + 1]; ++col) {
      const auto b = packed.begin() + start[col], e = packed.begin() + start[col + 1];
      if (e - b > 1) std::sort(b, e);
      for (std::uint32_t k = start[col]; k < start[col + 1];) {
        const std::uint64_t z = packed[k] >> 32;
        std::uint32_t u = k;
        for (; u < start[col + 1] && (packed[u] >> 32) == z; ++u)
          order_[u] = static_cast<int>(packed[u] & 0xFFFFFFFFu);
        rt.push_back({static_cast<int>(z), k, u});
        ct.push_back(static_cast<std::uint32_t>(col));
        k = u;
      }
      col_start_[col + 1] = static_cast<std::uint32_t>(rt.size());  // within the range, for now
    }
  });
  std::size_t total_runs = 0;
  for (int t = 0; t < T; ++t) total_runs += runs[t].size();
  runs_.reserve(total_runs);
  run_col_.reserve(total_runs);
  for (int t = 0; t < T; ++t) {
    const auto offset = static_cast<std::uint32_t>(runs_.size());
    for (std::size_t col = col_from[t]; col < col_from[t + 1]; ++col) col_start_[col + 1] += offset;
    runs_.insert(runs_.end(), runs[t].begin(), runs[t].end());
    run_col_.insert(run_col_.end(), run_col[t].begin(), run_col[t].end());
  }
}

double EstimateSpacing(const Points3& points, int samples, double quantile, int threads) {
  // The finite points: their count and bounding box in one pass; their indices listed only
  // when some are not finite (a scan of millions, all finite, needs no copy of its indices).
  std::size_t count = 0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    ++count;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (count < 2) return 0;
  std::vector<std::size_t> finite;
  if (count < points.size()) {
    finite.reserve(count);
    for (std::size_t i = 0; i < points.size(); ++i)
      if (points[i].allFinite()) finite.push_back(i);
  }
  auto finite_at = [&](std::size_t k) { return finite.empty() ? k : finite[k]; };
  // Pilot spacing: the bounding box's extent over sqrt(n) (a surface sampled n times). The
  // search is exact for any cell; four pilots build the grid two to three times faster than
  // one on a scan of a million points, and the radii searched are those of a one-pilot cell
  // (doubling up to 32 pilots).
  const double pilot = (hi - lo).norm() / std::sqrt(static_cast<double>(count));
  if (!(pilot > 0)) return 0;
  const double cell = 4 * pilot;
  const Grid grid(points, cell, nullptr, threads);
  const std::size_t m = std::min<std::size_t>(count, static_cast<std::size_t>(samples));
  std::vector<double> nn;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t i = finite_at(s * count / m);
    double best = std::numeric_limits<double>::infinity();
    for (double r = pilot; r < 64 * pilot && !std::isfinite(best); r *= 2) {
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
  const std::size_t q = std::min(
      nn.size() - 1,
      static_cast<std::size_t>(std::clamp(quantile, 0.0, 1.0) * static_cast<double>(nn.size())));
  std::nth_element(nn.begin(), nn.begin() + q, nn.end());
  return nn[q];
}

}  // namespace castbench::spatial
