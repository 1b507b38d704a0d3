// Our points and normals as PCL clouds, for the .cc files that wrap PCL (DESIGN.md: nothing
// public includes PCL, so only those files include this header). PCL works in float: the
// points are shifted by `origin` (their centroid, typically) so that float keeps the
// precision of coordinates far from the origin (robot-base frames are metres out).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "algorithms/core/types.h"

namespace castbench {

struct PclCloudWithNormals {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal>::Ptr normals{new pcl::PointCloud<pcl::Normal>};
};

inline PclCloudWithNormals ToPclWithNormals(const Points3& P, const Normals3& N,
                                            const Vec3& origin) {
  PclCloudWithNormals c;
  c.points->resize(P.size());
  c.normals->resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 q = P[i] - origin;
    (*c.points)[i] = pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                   static_cast<float>(q.z()));
    (*c.normals)[i] = pcl::Normal(static_cast<float>(N[i].x()), static_cast<float>(N[i].y()),
                                  static_cast<float>(N[i].z()));
  }
  return c;
}

}  // namespace castbench
