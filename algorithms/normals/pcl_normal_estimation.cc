#include "algorithms/normals/pcl_normal_estimation.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>

#include "algorithms/core/pcl_convert.h"
#include "algorithms/normals/internal.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::normals {

Termination PclNormalEstimation::Compute(const Points3& P, const Options& options,
                                         Result* r) const {
  const Vec3 origin = internal::Centroid(P);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 q = P[i] - origin;
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                static_cast<float>(q.z()));
  }
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(
      static_cast<unsigned>(spatial::ResolveThreads(options.threads)));
  ne.setInputCloud(cloud);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  ne.setSearchMethod(tree);
  ne.setKSearch(std::min(options.k, static_cast<int>(P.size())));
  pcl::PointCloud<pcl::Normal> out;
  ne.compute(out);
  if (out.size() != P.size()) {
    r->summary.message = "pcl::NormalEstimationOMP returned " + std::to_string(out.size()) +
                         " normals for " + std::to_string(P.size()) + " points";
    return Termination::kFailed;
  }
  r->curvature.assign(P.size(), 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const pcl::Normal& n = out[i];
    const Vec3 v(n.normal_x, n.normal_y, n.normal_z);
    if (!v.allFinite() || v.squaredNorm() < 0.25) continue;
    r->normals[i] = v;
    r->valid[i] = 1;
    r->curvature[i] = std::isfinite(n.curvature) ? n.curvature : 0.0;
  }
  return Termination::kFeasible;
}

}  // namespace castbench::normals
