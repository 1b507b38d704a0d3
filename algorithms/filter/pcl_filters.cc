// pcl::StatisticalOutlierRemoval and pcl::RadiusOutlierRemoval behind the filter interface.
// PCL's headers stay in this file. Coordinates are centred before the float conversion.
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "algorithms/filter/methods.h"
#include "algorithms/spatial/grid.h"

namespace castbench::filter {

namespace {

// The finite points as a PCL cloud, centred; `index` maps cloud -> input.
pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const Points3& points, std::vector<std::size_t>* index) {
  Vec3 c = Vec3::Zero();
  std::size_t n = 0;
  for (const auto& p : points)
    if (p.allFinite()) {
      c += p;
      ++n;
    }
  if (n > 0) c /= static_cast<double>(n);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(n);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const Vec3 q = points[i] - c;
    cloud->push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                   static_cast<float>(q.z())));
    index->push_back(i);
  }
  return cloud;
}

template <typename PclFilter>
void RunPcl(PclFilter& f, const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
            const std::vector<std::size_t>& index, Result* r) {
  f.setInputCloud(cloud);
  pcl::Indices kept;
  f.filter(kept);
  for (auto k : kept) r->keep[index[static_cast<std::size_t>(k)]] = 1;
}

}  // namespace

Result PclStatistical::Apply(const Points3& points, const Options& options) const {
  Result r;
  if (!CheckInput(points, options, &r)) return r;
  r.keep.assign(points.size(), 0);
  std::vector<std::size_t> index;
  auto cloud = ToPcl(points, &index);
  if (cloud->size() > static_cast<std::size_t>(options.sor_k)) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setMeanK(options.sor_k);
    sor.setStddevMulThresh(options.sor_stddev);
    RunPcl(sor, cloud, index, &r);
  } else {
    for (auto i : index) r.keep[i] = 1;
    r.summary.message = "fewer points than sor_k: nothing removed";
  }
  Finish(&r);
  return r;
}

Result PclRadius::Apply(const Points3& points, const Options& options) const {
  Result r;
  if (!CheckInput(points, options, &r)) return r;
  r.keep.assign(points.size(), 0);
  const double h = options.spacing > 0 ? options.spacing : spatial::EstimateSpacing(points);
  r.summary.spacing = h;
  std::vector<std::size_t> index;
  auto cloud = ToPcl(points, &index);
  if (h > 0 && !cloud->empty()) {
    r.summary.radius = options.radius_factor * h;
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setRadiusSearch(options.radius_factor * h);
    ror.setMinNeighborsInRadius(options.min_neighbors);
    RunPcl(ror, cloud, index, &r);
  } else {
    for (auto i : index) r.keep[i] = 1;
  }
  Finish(&r);
  return r;
}

}  // namespace castbench::filter
