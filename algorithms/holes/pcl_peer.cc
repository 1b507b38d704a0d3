// pcl_peer: a hole pipeline built from PCL alone, the peer of issue 9's speed target, run
// beside ours in the same benchmark: pcl::StatisticalOutlierRemoval (k 16, 2 sigma) ->
// pcl::NormalEstimationOMP (k 16, toward the viewpoint if given) -> pcl::BoundaryEstimation
// (the angle criterion, k 30, pi/2) -> pcl::EuclideanClusterExtraction of the boundary points
// (tolerance 2.5 spacings) -> per cluster a RANSAC 3D circle (pcl::SACMODEL_CIRCLE3D,
// threshold max(2 spacings, 0.1 mm)), kept if it holds >= 80 % of the cluster, min_rim_points,
// a diameter in range and covers min_coverage of 36 angular bins. The diameter is the plain
// fit (PCL has no rim-bias model); the axis is the circle's normal, toward the viewpoint if
// given. PCL's headers stay in this file.
#include <pcl/console/print.h>
#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>

#include "algorithms/circle/fit3d.h"
#include "algorithms/core/timer.h"
#include "algorithms/holes/geometry.h"
#include "algorithms/holes/holes.h"
#include "algorithms/spatial/grid.h"

namespace castbench::holes {

Result PclPeerDetect(const Points3& points, const Options& options) {
  Result r;
  r.summary.input_points = points.size();
  r.boundary.assign(points.size(), 0);
  r.keep.assign(points.size(), 0);
  std::vector<std::size_t> index;
  Vec3 origin = Vec3::Zero();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) {
      index.push_back(i);
      origin += points[i];
    }
  if (index.size() < 50) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "fewer than 50 finite points";
    return r;
  }
  origin /= static_cast<double>(index.size());
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  Stopwatch w;
  Cloud::Ptr in(new Cloud);
  in->reserve(index.size());
  for (std::size_t i : index) {
    const Vec3 q = points[i] - origin;
    in->push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                static_cast<float>(q.z())));
  }
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor(true);
  sor.setInputCloud(in);
  sor.setMeanK(16);
  sor.setStddevMulThresh(2.0);
  pcl::Indices kept;
  sor.filter(kept);
  Cloud::Ptr cloud(new Cloud);
  std::vector<std::size_t> orig;
  for (auto k : kept) {
    cloud->push_back((*in)[static_cast<std::size_t>(k)]);
    orig.push_back(index[static_cast<std::size_t>(k)]);
    r.keep[index[static_cast<std::size_t>(k)]] = 1;
  }
  r.summary.kept_points = cloud->size();
  r.summary.seconds_filter = w.Seconds();
  Points3 F;
  F.reserve(orig.size());
  for (std::size_t i : orig) F.push_back(points[i]);
  const double h = spatial::EstimateSpacing(F);
  r.summary.spacing = h;
  if (cloud->size() < 50 || !(h > 0)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "too few points after filtering";
    return r;
  }
  w = Stopwatch();
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(options.threads > 0 ? options.threads
                                                                              : 0);
  ne.setInputCloud(cloud);
  ne.setSearchMethod(tree);
  ne.setKSearch(16);
  if (options.viewpoint) {
    const Vec3 v = *options.viewpoint - origin;
    ne.setViewPoint(static_cast<float>(v.x()), static_cast<float>(v.y()),
                    static_cast<float>(v.z()));
  }
  ne.compute(*normals);
  r.summary.seconds_normals = w.Seconds();
  w = Stopwatch();
  pcl::BoundaryEstimation<pcl::PointXYZ, pcl::Normal, pcl::Boundary> be;
  be.setInputCloud(cloud);
  be.setInputNormals(normals);
  be.setSearchMethod(tree);
  be.setKSearch(30);
  be.setAngleThreshold(static_cast<float>(M_PI / 2));
  pcl::PointCloud<pcl::Boundary> bnd;
  be.compute(bnd);
  Cloud::Ptr bcloud(new Cloud);
  std::vector<std::size_t> bidx;
  for (std::size_t k = 0; k < bnd.size(); ++k)
    if (bnd[k].boundary_point && std::isfinite((*normals)[k].normal_x)) {
      bcloud->push_back((*cloud)[k]);
      bidx.push_back(orig[k]);
      r.boundary[orig[k]] = 1;
    }
  r.summary.boundary_points = bidx.size();
  r.summary.seconds_boundary = w.Seconds();
  w = Stopwatch();
  r.summary.termination = Termination::kFeasible;
  if (bcloud->empty()) {
    r.summary.message = "no boundary points";
    return r;
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr btree(new pcl::search::KdTree<pcl::PointXYZ>);
  btree->setInputCloud(bcloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(static_cast<float>(2.5 * h));
  ec.setMinClusterSize(options.min_rim_points);
  ec.setMaxClusterSize(static_cast<int>(bcloud->size()));
  ec.setSearchMethod(btree);
  ec.setInputCloud(bcloud);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  r.summary.rims = clusters.size();
  const double thr = std::max(2 * h, 0.1);
  // PCL's circle model prints an error for every degenerate RANSAC sample (three nearly
  // collinear rim points); the peer counts its rejections itself, so PCL is quiet here.
  const pcl::console::VERBOSITY_LEVEL verbosity = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  struct Restore {
    pcl::console::VERBOSITY_LEVEL level;
    ~Restore() { pcl::console::setVerbosityLevel(level); }
  } restore{verbosity};
  for (const auto& cl : clusters) {
    Cloud::Ptr cc(new Cloud);
    for (auto k : cl.indices) cc->push_back((*bcloud)[static_cast<std::size_t>(k)]);
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setModelType(pcl::SACMODEL_CIRCLE3D);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(thr);
    seg.setMaxIterations(1000);
    seg.setRadiusLimits(options.min_diameter / 2, options.max_diameter / 2);
    seg.setInputCloud(cc);
    pcl::PointIndices inl;
    pcl::ModelCoefficients coef;
    seg.segment(inl, coef);
    if (coef.values.size() < 7 ||
        static_cast<double>(inl.indices.size()) < 0.8 * static_cast<double>(cl.indices.size())) {
      ++r.summary.rejected_fit;
      continue;
    }
    const Vec3 c = origin + Vec3(coef.values[0], coef.values[1], coef.values[2]);
    const double rad = coef.values[3];
    Vec3 n = Vec3(coef.values[4], coef.values[5], coef.values[6]).normalized();
    Points3 rim;
    for (auto k : inl.indices) {
      const auto& q = (*cc)[static_cast<std::size_t>(k)];
      rim.push_back(origin + Vec3(q.x, q.y, q.z));
    }
    const double coverage = internal::Coverage(rim, c, n);
    if (!(2 * rad >= options.min_diameter && 2 * rad <= options.max_diameter) ||
        coverage < options.min_coverage) {
      ++r.summary.rejected_open;
      continue;
    }
    if (options.viewpoint && n.dot(*options.viewpoint - c) < 0) n = -n;
    Hole hole;
    hole.center = c;
    hole.axis = n;
    hole.diameter = hole.diameter_uncorrected = 2 * rad;
    hole.coverage = coverage;
    hole.spacing = h;
    for (auto k : inl.indices)
      hole.rim.push_back(bidx[static_cast<std::size_t>(cl.indices[static_cast<std::size_t>(k)])]);
    r.holes.push_back(std::move(hole));
  }
  r.summary.seconds_holes = w.Seconds();
  if (r.holes.empty()) r.summary.message = "no hole";
  return r;
}

}  // namespace castbench::holes
