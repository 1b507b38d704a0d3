// Internal to the normals family: exact k-nearest neighbours on a uniform grid, per-point PCA
// over them (pca_knn, crease_aware), per-cell PCA on spatial::Grid (pca_cells, the family's
// orientation), and Hoppe's propagation over either graph.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "algorithms/core/types.h"
#include "algorithms/spatial/grid.h"

namespace castbench::normals::internal {

// A uniform grid over the bounding box for exact k-nearest-neighbour queries on scanned
// surfaces: the cell size is tuned so that a cell holds about k/2 points (a surface crosses
// ~9 of the 27 cells around a point), and a query widens its block of cells until the k-th
// distance is inside it, so the answer is exact whatever the density.
class KnnGrid {
 public:
  KnnGrid(const Points3& P, int k) {
    lo_ = hi_ = P.front();
    for (const auto& p : P) {
      lo_ = lo_.cwiseMin(p);
      hi_ = hi_.cwiseMax(p);
    }
    const Vec3 ext = (hi_ - lo_).cwiseMax(1e-12 * (1 + (hi_ - lo_).norm()));
    const double n = static_cast<double>(P.size());
    // First guess: a surface's area ~ the sum of the box's three face areas / 2.
    const double area = 0.5 * (ext.x() * ext.y() + ext.y() * ext.z() + ext.x() * ext.z());
    h_ = std::sqrt(area * 0.5 * k / n);
    for (int pass = 0; pass < 2; ++pass) {
      Build(P);
      if (pass == 0) {
        std::size_t nonempty = 0;
        for (std::size_t c = 0; c + 1 < start_.size(); ++c) nonempty += start_[c + 1] > start_[c];
        const double occupancy = n / static_cast<double>(std::max<std::size_t>(nonempty, 1));
        h_ *= std::sqrt(0.5 * k / occupancy);
      }
    }
  }

  // The k nearest points of q (q itself included when it is one of P), unsorted.
  int Nearest(const Points3& P, const Vec3& q, int k, std::vector<std::pair<double, int>>* buf,
              int* out) const {
    const int cx = Cell(q.x(), 0), cy = Cell(q.y(), 1), cz = Cell(q.z(), 2);
    const int total = static_cast<int>(P.size());
    for (int r = 1;;) {
      buf->clear();
      const int x0 = std::max(cx - r, 0), x1 = std::min(cx + r, dims_[0] - 1);
      const int y0 = std::max(cy - r, 0), y1 = std::min(cy + r, dims_[1] - 1);
      const int z0 = std::max(cz - r, 0), z1 = std::min(cz + r, dims_[2] - 1);
      for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y) {
          const std::size_t row = Index(0, y, z);
          for (int j = start_[row + x0]; j < start_[row + x1 + 1]; ++j) {
            const int p = order_[j];
            buf->emplace_back((P[p] - q).squaredNorm(), p);
          }
        }
      const bool whole = x0 == 0 && y0 == 0 && z0 == 0 && x1 == dims_[0] - 1 &&
                         y1 == dims_[1] - 1 && z1 == dims_[2] - 1;
      const int m = std::min(k, static_cast<int>(buf->size()));
      if (static_cast<int>(buf->size()) >= k || whole || m == total) {
        std::nth_element(buf->begin(), buf->begin() + (m - 1), buf->end());
        const double kth = (*buf)[m - 1].first;
        if (whole || kth <= (r * h_) * (r * h_)) {
          for (int j = 0; j < m; ++j) out[j] = (*buf)[j].second;
          return m;
        }
        // The true k-th distance is at most this one: a block of that half-width suffices.
        r = std::max(r + 1, static_cast<int>(std::ceil(std::sqrt(kth) / h_)));
      } else {
        r *= 2;
      }
    }
  }

 private:
  int Cell(double v, int axis) const {
    const double f = (v - lo_(axis)) / h_;
    return std::clamp(static_cast<int>(std::floor(f)), 0, dims_[axis] - 1);
  }
  std::size_t Index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
  }
  void Build(const Points3& P) {
    // Keep the dense table within a few cells per point.
    const double limit = std::max(4.0 * static_cast<double>(P.size()), 1e6);
    for (;;) {
      double cells = 1;
      for (int a = 0; a < 3; ++a) {
        dims_[a] = std::max(1, static_cast<int>(std::floor((hi_(a) - lo_(a)) / h_)) + 1);
        cells *= dims_[a];
      }
      if (cells <= limit) break;
      h_ *= std::cbrt(cells / limit) * 1.01;
    }
    const std::size_t cells = Index(0, 0, dims_[2]);
    start_.assign(cells + 1, 0);
    std::vector<std::size_t> cell_of(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {
      cell_of[i] = Index(Cell(P[i].x(), 0), Cell(P[i].y(), 1), Cell(P[i].z(), 2));
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    order_.assign(P.size(), 0);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < P.size(); ++i) order_[fill[cell_of[i]]++] = static_cast<int>(i);
  }

  Vec3 lo_, hi_;
  double h_ = 1;
  int dims_[3] = {1, 1, 1};
  std::vector<int> start_, order_;
};

// Per-point PCA over the k nearest neighbours (the point itself included).
struct KnnPca {
  int k = 0;
  std::vector<int> nbr;  // nbr[i * k + j], j < count[i]
  std::vector<int> count;
  Normals3 normal;                // unit, unoriented; zero where !ok
  Points3 mean;                   // neighbourhood centroid
  std::vector<double> lambda0;    // smallest eigenvalue of the scatter (sum, not mean)
  std::vector<double> curvature;  // lambda_0 / sum
  std::vector<std::uint8_t> ok;
};
// k is clamped to the point count. Parallel over points; the result does not depend on threads.
KnnPca ComputeKnnPca(const Points3& P, int k, int threads);
// The same from neighbour lists the caller has: point i and nbr[i * stride + j] (nearest
// first, excluding i, -1 ending a short list) up to k in all.
KnnPca KnnPcaFromNeighbours(const Points3& P, const std::vector<int>& nbr, int stride, int k,
                            int threads);

// Hoppe's propagation over the k-neighbour graph (pca_knn's orientation, unchanged): Prim's
// MST with weights 1 - |n_i . n_j| from each component's lowest-curvature point, then each
// component flipped so that most normals point away from `centroid`.
void OrientOverKnn(const Points3& P, const KnnPca& g, const Vec3& centroid, Normals3* normals);

// Per-cell PCA: the scatter of the points in the 3 x 3 x 3 block of cells around each cell.
struct CellPca {
  explicit CellPca(const Points3& P, double cell) : own_(std::in_place, P, cell) {}
  explicit CellPca(const spatial::Grid& g) : given_(&g) {}  // the caller's grid, kept alive
  const spatial::Grid& grid() const { return own_ ? *own_ : *given_; }
  Normals3 normal;  // per run (non-empty cell); unit; zero where !ok
  std::vector<double> curvature, count;
  std::vector<double> lambda0;  // smallest eigenvalue of the block's covariance (mean square)
  Points3 mean;                 // block centroid
  std::vector<std::uint8_t> ok;

 private:
  std::optional<spatial::Grid> own_;
  const spatial::Grid* given_ = nullptr;
};
// cell <= 0: 3 x the estimated spacing. Returns null for fewer than 3 points or no spacing.
// `grid` (optional): a grid of these very points with this cell, used instead of a new one.
std::optional<CellPca> ComputeCellPca(const Points3& P, double cell, int threads,
                                      double* spacing = nullptr,
                                      const spatial::Grid* grid = nullptr);
// Orients the cells' normals: Hoppe's propagation over the block adjacency, then each
// component away from `centroid` (weighted by the cells' point counts).
void OrientCells(const Vec3& centroid, CellPca* c);

Vec3 Centroid(const Points3& P);

}  // namespace castbench::normals::internal
