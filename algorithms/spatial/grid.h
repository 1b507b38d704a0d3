// A dense uniform grid over a point cloud for fixed-radius neighbour search: points are
// counting-sorted by cell (O(n)), a query visits the cells overlapping its box. Non-finite
// points (and points masked out) are not stored. If the bounding box would need more than
// kMaxCells cells the cell size grows (queries stay exact, only slower).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "algorithms/core/types.h"

namespace castbench::spatial {

class Grid {
 public:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 24;

  // `mask` (optional): only points with mask[i] != 0 are stored.
  Grid(const Points3& points, double cell, const std::vector<std::uint8_t>* mask = nullptr);

  double cell() const { return cell_; }
  std::size_t stored() const { return order_.size(); }
  const Points3& points() const { return *points_; }

  // Cell coordinates of p (clamped into the grid).
  void CellOf(const Vec3& p, int* ix, int* iy, int* iz) const {
    *ix = Clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / cell_)), nx_);
    *iy = Clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / cell_)), ny_);
    *iz = Clamp(static_cast<int>(std::floor((p.z() - origin_.z()) / cell_)), nz_);
  }

  // fn(index) for every stored point in the cells overlapping the cube [q - r, q + r];
  // the caller tests the distance. fn returns false to stop early.
  template <typename F>
  void ForEachInBox(const Vec3& q, double r, F&& fn) const {
    if (order_.empty()) return;
    const int x0 = Clamp(static_cast<int>(std::floor((q.x() - r - origin_.x()) / cell_)), nx_);
    const int x1 = Clamp(static_cast<int>(std::floor((q.x() + r - origin_.x()) / cell_)), nx_);
    const int y0 = Clamp(static_cast<int>(std::floor((q.y() - r - origin_.y()) / cell_)), ny_);
    const int y1 = Clamp(static_cast<int>(std::floor((q.y() + r - origin_.y()) / cell_)), ny_);
    const int z0 = Clamp(static_cast<int>(std::floor((q.z() - r - origin_.z()) / cell_)), nz_);
    const int z1 = Clamp(static_cast<int>(std::floor((q.z() + r - origin_.z()) / cell_)), nz_);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y) {
        const std::size_t row = (static_cast<std::size_t>(z) * ny_ + y) * nx_;
        const std::uint32_t b = start_[row + x0], e = start_[row + x1 + 1];
        for (std::uint32_t k = b; k < e; ++k)
          if (!fn(order_[k])) return;
      }
  }

  // Indices of stored points within distance r of q (squared test, r inclusive).
  void Radius(const Vec3& q, double r, std::vector<int>* out) const {
    out->clear();
    const double r2 = r * r;
    const Points3& P = *points_;
    ForEachInBox(q, r, [&](int i) {
      if ((P[i] - q).squaredNorm() <= r2) out->push_back(i);
      return true;
    });
  }

  // Cells as ranges of the sorted order (for per-cell work).
  std::size_t cells() const { return start_.size() - 1; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  const std::vector<std::uint32_t>& start() const { return start_; }
  const std::vector<int>& order() const { return order_; }

 private:
  static int Clamp(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }

  const Points3* points_;
  double cell_;
  Vec3 origin_ = Vec3::Zero();
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::uint32_t> start_;  // per cell, into order_, plus one
  std::vector<int> order_;
};

// Median nearest-neighbour distance over up to `samples` evenly strided finite points (the
// point spacing); 0 for fewer than 2 finite points.
double EstimateSpacing(const Points3& points, int samples = 4096);

}  // namespace castbench::spatial
