#include "algorithms/segment/pcl_region_growing.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "algorithms/core/pcl_convert.h"
#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"

namespace castbench::segment {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Result PclRegionGrowing::Segment(const Points3& P, const Normals3* N,
                                 const Options& options) const {
  Result result;
  Stopwatch watch;
  WorkingSet w;
  if (!Prepare(P, N, options, &w, &result)) {
    result.summary.seconds = watch.Seconds();
    return result;
  }
  Vec3 c = Vec3::Zero();
  for (const auto& p : w.points) c += p;
  c /= static_cast<double>(w.points.size());
  PclCloudWithNormals cloud = ToPclWithNormals(w.points, w.normals, c);
  for (std::size_t i = 0; i < w.points.size(); ++i)
    (*cloud.normals)[i].curvature = static_cast<float>(w.curvature[i]);
  std::vector<double> curv = w.curvature;
  const auto q75 = curv.begin() + static_cast<std::ptrdiff_t>(curv.size() * 3 / 4);
  std::nth_element(curv.begin(), q75, curv.end());
  const double curvature_threshold = std::max(2.0 * *q75, 1e-6);

  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> reg;
  reg.setMinClusterSize(static_cast<int>(w.min_points));
  reg.setMaxClusterSize(static_cast<int>(w.points.size()));
  reg.setSearchMethod(tree);
  reg.setNumberOfNeighbours(w.k);
  reg.setInputCloud(cloud.points);
  reg.setInputNormals(cloud.normals);
  reg.setSmoothnessThreshold(static_cast<float>(options.normal_angle_deg / 2 * kPi / 180));
  reg.setCurvatureThreshold(static_cast<float>(curvature_threshold));
  std::vector<pcl::PointIndices> clusters;
  reg.extract(clusters);

  std::vector<Proposal> proposals;
  for (std::size_t ci = 0; ci < clusters.size(); ++ci) {
    pcl::IndicesPtr idx(new pcl::Indices(clusters[ci].indices));
    const unsigned seed =
        static_cast<unsigned>(DeriveSeed(options.seed, "pcl_region_growing", ci) & 0x7fffffff);
    pcl::ModelCoefficients coef;
    pcl::PointIndices plane_in, cyl_in;
    {
      pcl::SACSegmentation<pcl::PointXYZ> sac;
      sac.setModelType(pcl::SACMODEL_PLANE);
      sac.setMethodType(pcl::SAC_RANSAC);
      sac.setDistanceThreshold(w.epsilon);
      sac.setMaxIterations(200);
      sac.setOptimizeCoefficients(true);
      sac.setNumberOfThreads(1);
      sac.setInputCloud(cloud.points);
      sac.setIndices(idx);
      srand(seed);
      sac.segment(plane_in, coef);
    }
    const double nclu = static_cast<double>(idx->size());
    if (static_cast<double>(plane_in.indices.size()) < 0.9 * nclu) {
      pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> sac;
      sac.setModelType(pcl::SACMODEL_CYLINDER);
      sac.setMethodType(pcl::SAC_RANSAC);
      sac.setDistanceThreshold(w.epsilon);
      sac.setNormalDistanceWeight(0.1);
      sac.setRadiusLimits(options.min_radius, options.max_radius);
      sac.setMaxIterations(1000);
      sac.setOptimizeCoefficients(true);
      sac.setInputCloud(cloud.points);
      sac.setInputNormals(cloud.normals);
      sac.setIndices(idx);
      srand(seed);
      sac.segment(cyl_in, coef);
    }
    Proposal p;
    const bool cyl = cyl_in.indices.size() > plane_in.indices.size();
    p.type = cyl ? PrimitiveType::kCylinder : PrimitiveType::kPlane;
    for (auto i : (cyl ? cyl_in : plane_in).indices) p.indices.push_back(static_cast<int>(i));
    std::sort(p.indices.begin(), p.indices.end());
    if (!p.indices.empty()) proposals.push_back(std::move(p));
  }
  Complete(P, w, proposals, options, &result);
  result.summary.seconds = watch.Seconds();
  return result;
}

}  // namespace castbench::segment
