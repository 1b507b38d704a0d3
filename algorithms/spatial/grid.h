// A uniform grid over a point cloud for fixed-radius neighbour search, sized for 2.5D scans:
// a dense 2D array of columns over the two axes of largest extent, each column's points
// sorted along the third axis and grouped into runs of equal cell index ("cells": the
// non-empty cubes of edge `cell`). Memory is O(n + columns), not O(volume), so outliers far
// off the surface cost nothing. Non-finite points (and points masked out) are not stored.
// Columns are capped at kMaxColumns by widening them (queries stay exact).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "algorithms/core/types.h"

namespace castbench::spatial {

class Grid {
 public:
  static constexpr std::size_t kMaxColumns = std::size_t{1} << 22;

  struct Run {
    int zc;               // cell index along the column axis
    std::uint32_t begin;  // range in order()
    std::uint32_t end;
  };

  // Clouds of at least this many points are gridded on `threads` threads.
  static constexpr std::size_t kParallelPoints = std::size_t{1} << 17;

  // `mask` (optional): only points with mask[i] != 0 are stored. `threads` as everywhere
  // (0: all cores; algorithms/core/threads.h); the grid is the same for any count.
  Grid(const Points3& points, double cell, const std::vector<std::uint8_t>* mask = nullptr,
       int threads = 1);

  double cell() const { return cell_; }
  double column_cell() const { return col_cell_; }
  std::size_t stored() const { return order_.size(); }
  const Points3& points() const { return *points_; }
  const std::vector<int>& order() const { return order_; }
  const std::vector<Run>& runs() const { return runs_; }

  // fn(run) for every run (non-empty cell) overlapping the box [lo, hi] (per axis). fn
  // returns false to stop early; then so does this (false; true when every run was visited).
  template <typename F>
  bool ForEachRunInAabb(const Vec3& lo, const Vec3& hi, F&& fn) const {
    if (order_.empty()) return true;
    const BoxColumns c = Columns(lo, hi);
    for (int b = c.b0; b <= c.b1; ++b)
      for (int a = c.a0; a <= c.a1; ++a)
        if (!VisitColumn(a, b, c, fn)) return false;
    return true;
  }

  // The same for the cube [q - r, q + r].
  template <typename F>
  bool ForEachRunInBox(const Vec3& q, double r, F&& fn) const {
    return ForEachRunInAabb(q - Vec3::Constant(r), q + Vec3::Constant(r), fn);
  }

  // The runs of ForEachRunInBox, each once, in another order: where the box spans at least
  // three columns along both column axes, first the columns at its four corners and the middles
  // of its four sides (opposite ones in turn), then the rest row by row. A caller that stops
  // once it has seen the box's surroundings in every direction (a witness per octant) stops
  // sooner: raster order sees the last directions only in its last rows.
  template <typename F>
  bool ForEachRunInBoxSpread(const Vec3& q, double r, F&& fn) const {
    if (order_.empty()) return true;
    const Vec3 lo = q - Vec3::Constant(r), hi = q + Vec3::Constant(r);
    const BoxColumns c = Columns(lo, hi);
    const int a0 = c.a0, a1 = c.a1, b0 = c.b0, b1 = c.b1;
    if (a1 - a0 < 2 || b1 - b0 < 2) return ForEachRunInAabb(lo, hi, fn);
    auto column = [&](int a, int b) { return VisitColumn(a, b, c, fn); };
    const int am = (a0 + a1) / 2, bm = (b0 + b1) / 2;  // a0 < am < a1, b0 < bm < b1
    const int first[8][2] = {{a0, b0}, {a1, b1}, {a1, b0}, {a0, b1},
                             {am, b0}, {am, b1}, {a0, bm}, {a1, bm}};
    for (const auto& [a, b] : first)
      if (!column(a, b)) return false;
    for (int b = b0; b <= b1; ++b) {
      const bool edge_row = b == b0 || b == bm || b == b1;
      for (int a = a0; a <= a1; ++a) {
        if (edge_row && (a == a0 || a == a1 || (a == am && b != bm))) continue;  // visited
        if (!column(a, b)) return false;
      }
    }
    return true;
  }

  // fn(index) for every stored point in the cells overlapping the box [lo, hi]; the caller
  // tests the points. fn returns false to stop early.
  template <typename F>
  void ForEachInAabb(const Vec3& lo, const Vec3& hi, F&& fn) const {
    ForEachRunInAabb(lo, hi, [&](const Run& run) {
      for (std::uint32_t t = run.begin; t < run.end; ++t)
        if (!fn(order_[t])) return false;
      return true;
    });
  }

  // fn(index) for every stored point in the cells overlapping the cube [q - r, q + r];
  // the caller tests the distance. fn returns false to stop early.
  template <typename F>
  void ForEachInBox(const Vec3& q, double r, F&& fn) const {
    ForEachInAabb(q - Vec3::Constant(r), q + Vec3::Constant(r), fn);
  }

  // fn(run) for every run (non-empty cell) that may hold points x within `tol` of the plane
  // through q with unit normal n, |n.(x - q)| <= tol: per column, the cells along it that the
  // slab crosses over the column's box (a superset; the caller tests the points). fn returns
  // false to stop early. O(columns + runs visited), not O(points).
  template <typename F>
  bool ForEachRunInSlab(const Vec3& q, const Vec3& n, double tol, F&& fn) const {
    if (order_.empty() || !(tol >= 0) || !n.allFinite() || !q.allFinite()) return true;
    const double na = n(ax_[0]), nb = n(ax_[1]), nc = n(ax_[2]);
    const double qa = q(ax_[0]), qb = q(ax_[1]), qc = q(ax_[2]);
    // Slack for the rounding of the cell bounds below.
    const double slack = tol + 1e-9 * (cell_ + std::abs(qa) + std::abs(qb) + std::abs(qc));
    for (int b = 0; b < nb_; ++b) {
      const double b0 = ob_ + b * col_cell_ - qb, b1 = b0 + col_cell_;
      const double tb_lo = std::min(nb * b0, nb * b1), tb_hi = std::max(nb * b0, nb * b1);
      for (int a = 0; a < na_; ++a) {
        const std::size_t col = static_cast<std::size_t>(b) * na_ + a;
        const std::uint32_t k0 = col_start_[col], k1 = col_start_[col + 1];
        if (k0 == k1) continue;
        const double a0 = oa_ + a * col_cell_ - qa, a1 = a0 + col_cell_;
        const double lo = std::min(na * a0, na * a1) + tb_lo;
        const double hi = std::max(na * a0, na * a1) + tb_hi;
        // nc (c - qc) must lie in [-slack - hi, slack - lo].
        double zlo = -std::numeric_limits<double>::infinity(), zhi = -zlo;
        if (std::abs(nc) > 1e-12) {
          double c0 = (-slack - hi) / nc, c1 = (slack - lo) / nc;
          if (c0 > c1) std::swap(c0, c1);
          zlo = std::floor((qc + c0 - oc_) / cell_);
          zhi = std::floor((qc + c1 - oc_) / cell_);
        } else if (lo > slack || hi < -slack) {
          continue;
        }
        for (std::uint32_t k = k0; k < k1; ++k) {
          const Run& run = runs_[k];
          if (run.zc < zlo) continue;
          if (run.zc > zhi) break;
          if (!fn(run)) return false;
        }
      }
    }
    return true;
  }

  // fn(run) for every run (non-empty cell) in the 3 x 3 x 3 block of cells around `run`,
  // `run` included. Requires column_cell() == cell() for a cubic block.
  template <typename F>
  void ForEachRunInBlock(std::size_t run_index, F&& fn) const {
    const int zc = runs_[run_index].zc;
    const std::size_t col = run_col_[run_index];
    const int a = static_cast<int>(col % na_), b = static_cast<int>(col / na_);
    for (int db = -1; db <= 1; ++db)
      for (int da = -1; da <= 1; ++da) {
        const int A = a + da, B = b + db;
        if (A < 0 || B < 0 || A >= na_ || B >= nb_) continue;
        const std::size_t c = static_cast<std::size_t>(B) * na_ + A;
        for (std::uint32_t k = col_start_[c]; k < col_start_[c + 1]; ++k) {
          if (runs_[k].zc < zc - 1) continue;
          if (runs_[k].zc > zc + 1) break;
          fn(runs_[k]);
        }
      }
  }

 private:
  static int ClampCol(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }

  // The columns a0..a1 x b0..b1 and the cells zlo..zhi along them that the box [lo, hi]
  // overlaps.
  struct BoxColumns {
    int a0, a1, b0, b1;
    double zlo, zhi;
  };
  BoxColumns Columns(const Vec3& lo, const Vec3& hi) const {
    return {ClampCol(static_cast<int>(std::floor((lo(ax_[0]) - oa_) / col_cell_)), na_),
            ClampCol(static_cast<int>(std::floor((hi(ax_[0]) - oa_) / col_cell_)), na_),
            ClampCol(static_cast<int>(std::floor((lo(ax_[1]) - ob_) / col_cell_)), nb_),
            ClampCol(static_cast<int>(std::floor((hi(ax_[1]) - ob_) / col_cell_)), nb_),
            std::floor((lo(ax_[2]) - oc_) / cell_),
            std::floor((hi(ax_[2]) - oc_) / cell_)};
  }
  // fn(run) for the runs of column (a, b) within c's cells along it; false if fn stopped.
  template <typename F>
  bool VisitColumn(int a, int b, const BoxColumns& c, F& fn) const {
    const std::size_t col = static_cast<std::size_t>(b) * na_ + a;
    for (std::uint32_t k = col_start_[col]; k < col_start_[col + 1]; ++k) {
      const Run& run = runs_[k];
      if (run.zc < c.zlo) continue;
      if (run.zc > c.zhi) break;
      if (!fn(run)) return false;
    }
    return true;
  }

  const Points3* points_;
  double cell_, col_cell_;
  std::array<int, 3> ax_ = {0, 1, 2};  // column axes a, b; sorted axis c
  double oa_ = 0, ob_ = 0, oc_ = 0;
  int na_ = 1, nb_ = 1;
  std::vector<std::uint32_t> col_start_;  // per column, into runs_, plus one
  std::vector<Run> runs_;
  std::vector<std::uint32_t> run_col_;
  std::vector<int> order_;
};

// Median (or the `quantile`) of the nearest-neighbour distances over up to `samples` evenly
// strided finite points (the point spacing); 0 for fewer than 2 finite points.
// `threads` for its grid (Grid).
double EstimateSpacing(const Points3& points, int samples = 4096, double quantile = 0.5,
                       int threads = 1);

}  // namespace castbench::spatial
