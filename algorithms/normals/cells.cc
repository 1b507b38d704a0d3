#include <Eigen/Eigenvalues>
#include <algorithm>
#include <functional>
#include <limits>
#include <vector>

#include "algorithms/normals/internal.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::normals::internal {

std::optional<CellPca> ComputeCellPca(const Points3& points, double cell, int threads,
                                      double* spacing, const spatial::Grid* grid) {
  if (points.size() < 3) return std::nullopt;
  if (!(cell > 0)) {
    const double h = spatial::EstimateSpacing(points);
    if (spacing) *spacing = h;
    cell = 3 * h;
  }
  if (!(cell > 0) || !std::isfinite(cell)) return std::nullopt;
  std::optional<CellPca> out;
  if (grid != nullptr && &grid->points() == &points && grid->cell() == cell &&
      grid->column_cell() == cell)
    out.emplace(*grid);
  else
    out.emplace(points, cell);
  CellPca& c = *out;
  const auto& order = c.grid().order();
  const auto& runs = c.grid().runs();
  if (order.empty()) return std::nullopt;
  // Per-cell (run) moments about a common reference point: the first stored point.
  struct Moments {
    double n = 0;
    Vec3 s = Vec3::Zero();
    Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  };
  std::vector<Moments> mom(runs.size());
  const Vec3 ref = points[order[0]];
  spatial::ParallelFor(runs.size(), threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      Moments& m = mom[k];
      for (std::uint32_t t = runs[k].begin; t < runs[k].end; ++t) {
        const Vec3 q = points[order[t]] - ref;
        m.n += 1;
        m.s += q;
        m.ss += q * q.transpose();
      }
    }
  });
  c.normal.assign(runs.size(), Vec3::Zero());
  c.curvature.assign(runs.size(), 0.0);
  c.count.assign(runs.size(), 0.0);
  c.lambda0.assign(runs.size(), 0.0);
  c.mean.assign(runs.size(), Vec3::Zero());
  c.ok.assign(runs.size(), 0);
  spatial::ParallelFor(runs.size(), threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      double n = 0;
      Vec3 s = Vec3::Zero();
      Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
      c.grid().ForEachRunInBlock(k, [&](const spatial::Grid::Run& run) {
        const Moments& m = mom[&run - runs.data()];
        n += m.n;
        s += m.s;
        ss += m.ss;
      });
      c.count[k] = runs[k].end - runs[k].begin;
      if (n < 3) continue;
      const Vec3 mean = s / n;
      c.mean[k] = ref + mean;
      const Eigen::Matrix3d C = ss / n - mean * mean.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      const Vec3 ev = es.eigenvalues();
      if (!(ev(2) > 0) || !(ev(1) > 1e-10 * ev(2))) continue;
      c.normal[k] = es.eigenvectors().col(0).normalized();
      c.curvature[k] = std::max(ev(0), 0.0) / ev.sum();
      c.lambda0[k] = std::max(ev(0), 0.0);
      c.ok[k] = 1;
    }
  });
  return out;
}

namespace {

// A min-heap of four children per node over the nodes 0 .. n - 1, keyed by (key[node],
// node), with decrease-key: half the depth of a binary heap, a node's children share a cache
// line or two, and a node is in it once (a lazy queue also holds its superseded entries).
class NodeHeap {
 public:
  NodeHeap(std::size_t n, const std::vector<float>& key) : key_(key), pos_(n, -1) {}
  bool empty() const { return v_.empty(); }
  // Insert `node`, or move it up after its key was lowered.
  void Update(int node) {
    if (pos_[node] < 0) {
      pos_[node] = static_cast<int>(v_.size());
      v_.push_back(node);
    }
    std::size_t i = static_cast<std::size_t>(pos_[node]);
    while (i > 0) {
      const std::size_t p = (i - 1) / 4;
      if (!Less(node, v_[p])) break;
      Place(i, v_[p]);
      i = p;
    }
    Place(i, node);
  }
  int Pop() {
    const int top = v_.front();
    const int last = v_.back();
    v_.pop_back();
    pos_[top] = -1;
    const std::size_t n = v_.size();
    if (n == 0) return top;
    std::size_t i = 0;
    for (;;) {
      const std::size_t c0 = 4 * i + 1;
      if (c0 >= n) break;
      std::size_t m = c0;
      const std::size_t c_end = std::min(c0 + 4, n);
      for (std::size_t ch = c0 + 1; ch < c_end; ++ch)
        if (Less(v_[ch], v_[m])) m = ch;
      if (!Less(v_[m], last)) break;
      Place(i, v_[m]);
      i = m;
    }
    Place(i, last);
    return top;
  }

 private:
  bool Less(int a, int b) const { return key_[a] < key_[b] || (key_[a] == key_[b] && a < b); }
  void Place(std::size_t i, int node) {
    v_[i] = node;
    pos_[node] = static_cast<int>(i);
  }
  const std::vector<float>& key_;
  std::vector<int> pos_;  // index in v_, -1 if not in the heap
  std::vector<int> v_;
};

}  // namespace

void OrientCells(const Vec3& centroid, CellPca* c) {
  const auto& runs = c->grid().runs();
  const std::size_t n = runs.size();
  Normals3& N = c->normal;
  std::vector<char> done(n, 0);
  std::vector<int> order;
  for (std::size_t i = 0; i < n; ++i)
    if (c->ok[i]) order.push_back(static_cast<int>(i));
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return c->curvature[a] < c->curvature[b]; });
  std::vector<int> component;
  // Prim's order: a node's key is the lightest edge to it from the tree so far, kept only if
  // strictly lighter than the one it has (so its parent is the first to offer that weight),
  // and the lightest (key, node) is taken next. A lazy queue of (weight, node, parent)
  // entries, skipping those of nodes already taken, takes the same nodes in the same order
  // from the same parents. On the 5.15 M-point specimen (765 k cells, 2.05 M entries in a
  // lazy queue) this loop takes 0.275 s; 0.49 s with std::priority_queue, 0.37 s with a lazy
  // 4-ary heap (the normals the same bytes).
  std::vector<float> queued(n, std::numeric_limits<float>::infinity());
  std::vector<int> parent(n, -1);
  NodeHeap heap(n, queued);
  for (int root : order) {
    if (done[root]) continue;
    component.clear();
    queued[root] = 0;
    heap.Update(root);
    while (!heap.empty()) {
      const int v = heap.Pop();
      done[v] = 1;
      component.push_back(v);
      if (parent[v] >= 0 && N[v].dot(N[parent[v]]) < 0) N[v] = -N[v];
      c->grid().ForEachRunInBlock(static_cast<std::size_t>(v), [&](const spatial::Grid::Run& run) {
        const int u = static_cast<int>(&run - runs.data());
        if (done[u] || !c->ok[u]) return;
        const auto w = static_cast<float>(1.0 - std::fabs(N[u].dot(N[v])));
        if (!(w < queued[u])) return;
        queued[u] = w;
        parent[u] = v;
        heap.Update(u);
      });
    }
    double outward = 0;
    for (int v : component) outward += c->count[v] * N[v].dot(c->mean[v] - centroid);
    if (outward < 0)
      for (int v : component) N[v] = -N[v];
  }
}

}  // namespace castbench::normals::internal
