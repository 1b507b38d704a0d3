#include "algorithms/normals/normals.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace castbench::normals {

namespace {

// A uniform grid over the bounding box for exact k-nearest-neighbour queries on scanned
// surfaces: the cell size is tuned so that a cell holds about k/2 points (a surface crosses
// ~9 of the 27 cells around a point), and a query widens its block of cells until the k-th
// distance is inside it, so the answer is exact whatever the density.
class Grid {
 public:
  Grid(const Points3& P, int k) {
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

}  // namespace

Estimate EstimateNormals(const Points3& P, const Options& options) {
  if (options.k < 3) throw std::invalid_argument("normals: k must be >= 3");
  const std::size_t n = P.size();
  Estimate out;
  out.normals.assign(n, Vec3::Zero());
  out.curvature.assign(n, 0.0);
  if (n < 3) return out;
  Vec3 c = Vec3::Zero();
  for (const auto& p : P) c += p;
  c /= static_cast<double>(n);
  const int k = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(options.k), n));
  // Neighbour lists, flattened: nbr[i * k + j], count[i] valid entries.
  std::vector<int> nbr(n * static_cast<std::size_t>(k), -1);
  std::vector<int> count(n, 0);
  const Grid grid(P, k);
  std::vector<std::pair<double, int>> scratch;
  for (std::size_t i = 0; i < n; ++i) {
    const int found = grid.Nearest(P, P[i], k, &scratch, nbr.data() + i * k);
    count[i] = found;
    const int* nb = nbr.data() + i * k;
    Vec3 m = Vec3::Zero();
    for (int j = 0; j < found; ++j) m += P[nb[j]];
    m /= static_cast<double>(std::max(found, 1));
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int j = 0; j < found; ++j) {
      const Vec3 q = P[nb[j]] - m;
      C.selfadjointView<Eigen::Lower>().rankUpdate(q);
    }
    C = C.selfadjointView<Eigen::Lower>();
    if (found < 3 || !(C.trace() > 0)) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(C);
    const Vec3 ev = es.eigenvalues();
    if (!(ev(1) > 1e-14 * ev(2))) continue;  // collinear neighbourhood: no normal
    out.normals[i] = es.eigenvectors().col(0).normalized();
    out.curvature[i] = std::max(ev(0), 0.0) / ev.sum();
  }
  if (options.viewpoint) {
    for (std::size_t i = 0; i < n; ++i)
      if (out.normals[i].dot(*options.viewpoint - P[i]) < 0) out.normals[i] = -out.normals[i];
    return out;
  }
  // Prim's minimum spanning tree over the (symmetrised by use) k-neighbour graph, each
  // component from its lowest-curvature point; a child takes the sign agreeing with its parent.
  std::vector<char> done(n, 0);
  struct Item {
    float weight;
    int node, parent;
    bool operator>(const Item& o) const {
      return weight > o.weight || (weight == o.weight && node > o.node);
    }
  };
  std::vector<int> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return out.curvature[a] < out.curvature[b]; });
  for (int root : order) {
    if (done[root] || out.normals[root].squaredNorm() == 0) continue;
    std::vector<int> component;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    pq.push({0.0f, root, -1});
    while (!pq.empty()) {
      const Item top = pq.top();
      pq.pop();
      const int v = top.node, parent = top.parent;
      if (done[v]) continue;
      done[v] = 1;
      component.push_back(v);
      if (parent >= 0 && out.normals[v].dot(out.normals[parent]) < 0)
        out.normals[v] = -out.normals[v];
      const int* nb = nbr.data() + static_cast<std::size_t>(v) * k;
      for (int j = 0; j < count[v]; ++j) {
        const int u = nb[j];
        if (done[u] || out.normals[u].squaredNorm() == 0) continue;
        pq.push({static_cast<float>(1.0 - std::fabs(out.normals[u].dot(out.normals[v]))), u, v});
      }
    }
    // Each connected component: most normals away from the cloud's centroid.
    double outward = 0;
    for (int v : component) outward += out.normals[v].dot(P[v] - c);
    if (outward < 0)
      for (int v : component) out.normals[v] = -out.normals[v];
  }
  return out;
}

}  // namespace castbench::normals
