// pcl::BoundaryEstimation behind the boundary interface; PCL's headers stay in this file.
#include <pcl/features/boundary.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "algorithms/boundary/methods.h"

namespace castbench::boundary {

Result PclAngle::Detect(const Points3& P, const Normals3& N, const Options& options) const {
  Result r;
  if (!CheckInput(P, N, options, &r)) return r;
  r.boundary.assign(P.size(), 0);
  Vec3 c = Vec3::Zero();
  for (const auto& p : P) c += p;
  c /= static_cast<double>(P.size());
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  cloud->resize(P.size());
  normals->resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 q = P[i] - c;
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                static_cast<float>(q.z()));
    (*normals)[i] = pcl::Normal(static_cast<float>(N[i].x()), static_cast<float>(N[i].y()),
                                static_cast<float>(N[i].z()));
  }
  pcl::BoundaryEstimation<pcl::PointXYZ, pcl::Normal, pcl::Boundary> est;
  est.setInputCloud(cloud);
  est.setInputNormals(normals);
  est.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  est.setKSearch(std::min<int>(options.pcl_k, static_cast<int>(P.size())));
  est.setAngleThreshold(static_cast<float>(options.pcl_angle_threshold));
  pcl::PointCloud<pcl::Boundary> out;
  est.compute(out);
  for (std::size_t i = 0; i < P.size() && i < out.size(); ++i)
    r.boundary[i] = (out[i].boundary_point != 0 && N[i].squaredNorm() > 0) ? 1 : 0;
  Finish(&r);
  return r;
}

}  // namespace castbench::boundary
