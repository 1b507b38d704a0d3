// pcl::BoundaryEstimation behind the boundary interface; PCL's headers stay in this file.
#include <pcl/features/boundary.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "algorithms/boundary/methods.h"
#include "algorithms/core/pcl_convert.h"

namespace castbench::boundary {

Result PclAngle::Detect(const Points3& P, const Normals3& N, const Options& options) const {
  Result r;
  if (!CheckInput(P, N, options, &r)) return r;
  r.boundary.assign(P.size(), 0);
  Vec3 c = Vec3::Zero();
  for (const auto& p : P) c += p;
  c /= static_cast<double>(P.size());
  const PclCloudWithNormals pc = ToPclWithNormals(P, N, c);
  pcl::BoundaryEstimation<pcl::PointXYZ, pcl::Normal, pcl::Boundary> est;
  est.setInputCloud(pc.points);
  est.setInputNormals(pc.normals);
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
