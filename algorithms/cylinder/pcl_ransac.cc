#include "algorithms/cylinder/pcl_ransac.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "algorithms/core/pcl_convert.h"
#include "algorithms/core/timer.h"

namespace castbench::cylinder {

Result PclRansac::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Normals3 estimated;
  N = &NormalsOrEstimate(P, N, options, &estimated);
  const Vec3 c = Centroid(P);
  const PclCloudWithNormals pc = ToPclWithNormals(P, *N, c);
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_CYLINDER);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setNormalDistanceWeight(0.1);
  seg.setMaxIterations(options.ransac_iterations);
  seg.setDistanceThreshold(options.inlier_threshold);
  seg.setRadiusLimits(options.min_radius, options.max_radius);
  seg.setProbability(0.999);
  seg.setInputCloud(pc.points);
  seg.setInputNormals(pc.normals);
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
