// The filter family's methods, registered explicitly.
#include <memory>

#include "algorithms/filter/methods.h"

namespace castbench::filter {

const Registry<Filter>& Filters() {
  static const Registry<Filter> registry = [] {
    Registry<Filter> r("filter");
    r.Add("invalid", "drop non-finite points only", std::make_unique<Invalid>());
    r.Add("grid_radius",
          "ours: >= min_neighbors points within radius_factor x spacing (uniform grid, threads)",
          std::make_unique<GridRadius>());
    r.Add("paper_radius_count",
          "paper formulas 1-2 as written: R = 5 sigma_d (pooled 50-NN distances), D_rmin = 50",
          std::make_unique<PaperRadiusCount>());
    r.Add("pcl_statistical", "pcl::StatisticalOutlierRemoval, k = 50, mean + 1 sigma",
          std::make_unique<PclStatistical>());
    r.Add("pcl_radius", "pcl::RadiusOutlierRemoval, same radius and count as grid_radius",
          std::make_unique<PclRadius>());
    r.Add("voxel_grid", "one point per voxel (2 x spacing): the one nearest the voxel centroid",
          std::make_unique<VoxelGrid>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::filter
