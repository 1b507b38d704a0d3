#include <Eigen/Eigenvalues>
#include <functional>
#include <queue>

#include "algorithms/normals/internal.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::normals::internal {

Vec3 Centroid(const Points3& P) {
  Vec3 c = Vec3::Zero();
  for (const auto& p : P) c += p;
  return P.empty() ? c : Vec3(c / static_cast<double>(P.size()));
}

namespace {

// The PCA of point i's neighbourhood g->nbr[i * k .. i * k + count[i]).
void PcaOf(const Points3& P, std::size_t i, KnnPca* g) {
  const int k = g->k;
  const int found = g->count[i];
  const int* nb = g->nbr.data() + i * k;
  Vec3 m = Vec3::Zero();
  for (int j = 0; j < found; ++j) m += P[nb[j]];
  m /= static_cast<double>(std::max(found, 1));
  g->mean[i] = m;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int j = 0; j < found; ++j) {
    const Vec3 q = P[nb[j]] - m;
    C.selfadjointView<Eigen::Lower>().rankUpdate(q);
  }
  C = C.selfadjointView<Eigen::Lower>();
  if (found < 3 || !(C.trace() > 0)) return;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(C);
  const Vec3 ev = es.eigenvalues();
  if (!(ev(1) > 1e-14 * ev(2))) return;  // collinear neighbourhood: no normal
  g->normal[i] = es.eigenvectors().col(0).normalized();
  g->lambda0[i] = std::max(ev(0), 0.0);
  g->curvature[i] = std::max(ev(0), 0.0) / ev.sum();
  g->ok[i] = 1;
}

KnnPca EmptyKnnPca(std::size_t n, int k) {
  KnnPca g;
  g.k = k;
  g.nbr.assign(n * static_cast<std::size_t>(k), -1);
  g.count.assign(n, 0);
  g.normal.assign(n, Vec3::Zero());
  g.mean.assign(n, Vec3::Zero());
  g.lambda0.assign(n, 0.0);
  g.curvature.assign(n, 0.0);
  g.ok.assign(n, 0);
  return g;
}

}  // namespace

KnnPca ComputeKnnPca(const Points3& P, int k_wanted, int threads) {
  const std::size_t n = P.size();
  const int k = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(k_wanted), n));
  KnnPca g = EmptyKnnPca(n, k);
  if (n < 3) return g;
  const KnnGrid grid(P, k);
  spatial::ParallelFor(n, threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<std::pair<double, int>> scratch;
    for (std::size_t i = lo; i < hi; ++i) {
      g.count[i] = grid.Nearest(P, P[i], k, &scratch, g.nbr.data() + i * k);
      PcaOf(P, i, &g);
    }
  });
  return g;
}

KnnPca KnnPcaFromNeighbours(const Points3& P, const std::vector<int>& nbr, int stride, int k_wanted,
                            int threads) {
  const std::size_t n = P.size();
  const int k = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(k_wanted), n));
  KnnPca g = EmptyKnnPca(n, k);
  if (n < 3) return g;
  spatial::ParallelFor(n, threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      int* out = g.nbr.data() + i * k;
      int found = 0;
      out[found++] = static_cast<int>(i);
      for (int j = 0; j < stride && found < k; ++j) {
        const int q = nbr[i * static_cast<std::size_t>(stride) + j];
        if (q < 0) break;
        out[found++] = q;
      }
      g.count[i] = found;
      PcaOf(P, i, &g);
    }
  });
  return g;
}

void OrientOverKnn(const Points3& P, const KnnPca& g, const Vec3& c, Normals3* normals) {
  Normals3& N = *normals;
  const std::size_t n = P.size();
  const int k = g.k;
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
                   [&](int a, int b) { return g.curvature[a] < g.curvature[b]; });
  std::vector<int> component;
  for (int root : order) {
    if (done[root] || N[root].squaredNorm() == 0) continue;
    component.clear();
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    pq.push({0.0f, root, -1});
    while (!pq.empty()) {
      const Item top = pq.top();
      pq.pop();
      const int v = top.node, parent = top.parent;
      if (done[v]) continue;
      done[v] = 1;
      component.push_back(v);
      if (parent >= 0 && N[v].dot(N[parent]) < 0) N[v] = -N[v];
      const int* nb = g.nbr.data() + static_cast<std::size_t>(v) * k;
      for (int j = 0; j < g.count[v]; ++j) {
        const int u = nb[j];
        if (done[u] || N[u].squaredNorm() == 0) continue;
        pq.push({static_cast<float>(1.0 - std::fabs(N[u].dot(N[v]))), u, v});
      }
    }
    // Each connected component: most normals away from the cloud's centroid.
    double outward = 0;
    for (int v : component) outward += N[v].dot(P[v] - c);
    if (outward < 0)
      for (int v : component) N[v] = -N[v];
  }
}

}  // namespace castbench::normals::internal
