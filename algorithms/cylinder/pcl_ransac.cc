#include "algorithms/cylinder/pcl_ransac.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "algorithms/core/timer.h"

namespace castbench::cylinder {

Result PclRansac::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Normals3 estimated;
  N = &NormalsOrEstimate(P, N, options, &estimated);
  const Vec3 c = Centroid(P);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  cloud->resize(P.size());
  normals->resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 q = P[i] - c;
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                static_cast<float>(q.z()));
    const Vec3& v = (*N)[i];
    (*normals)[i] = pcl::Normal(static_cast<float>(v.x()), static_cast<float>(v.y()),
                                static_cast<float>(v.z()));
  }
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_CYLINDER);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setNormalDistanceWeight(0.1);
  seg.setMaxIterations(options.ransac_iterations);
  seg.setDistanceThreshold(options.inlier_threshold);
  seg.setRadiusLimits(options.min_radius, options.max_radius);
  seg.setProbability(0.999);
  seg.setInputCloud(cloud);
  seg.setInputNormals(normals);
  pcl::ModelCoefficients coef;
  pcl::PointIndices inliers;
  seg.segment(inliers, coef);
  if (inliers.indices.size() < 6 || coef.values.size() != 7) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "RANSAC found no cylinder";
    return r;
  }
  r.cylinder.point = Vec3(coef.values[0], coef.values[1], coef.values[2]) + c;
  r.cylinder.axis = Vec3(coef.values[3], coef.values[4], coef.values[5]);
  r.cylinder.radius = coef.values[6];
  r.summary.termination = Termination::kFeasible;
  r.summary.iterations = -1;
  Points3 used;
  used.reserve(inliers.indices.size());
  for (int i : inliers.indices) used.push_back(P[i]);
  Finish(P, used, options, &r);
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::cylinder
