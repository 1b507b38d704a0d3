#include "algorithms/normals/normals.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace castbench::normals {

Estimate EstimateNormals(const Points3& P, const Options& options) {
  if (options.k < 3) throw std::invalid_argument("normals: k must be >= 3");
  const std::size_t n = P.size();
  Estimate out;
  out.normals.assign(n, Vec3::Zero());
  out.curvature.assign(n, 0.0);
  if (n < 3) return out;
  // Centre the cloud: the k-d tree stores floats, and offsets of ~1000 mm would cost digits.
  Vec3 c = Vec3::Zero();
  for (const auto& p : P) c += p;
  c /= static_cast<double>(n);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = P[i] - c;
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                static_cast<float>(q.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);  // unsorted results: faster, order unused
  tree.setInputCloud(cloud);
  const int k = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(options.k), n));
  // Neighbour lists, flattened: nbr[i * k + j], count[i] valid entries.
  std::vector<int> nbr(n * static_cast<std::size_t>(k), -1);
  std::vector<int> count(n, 0);
  std::vector<int> idx(k);
  std::vector<float> d2(k);
  for (std::size_t i = 0; i < n; ++i) {
    const int found = std::max(tree.nearestKSearch((*cloud)[i], k, idx, d2), 0);
    count[i] = found;
    std::copy(idx.begin(), idx.begin() + found, nbr.begin() + static_cast<std::ptrdiff_t>(i * k));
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
