// The segmentation family's methods, registered explicitly. Adding a method = one file pair and
// one line here; the conformance tests, accuracy runs and benchmarks pick it up by name.
#include <memory>

#include "algorithms/segment/cgal_efficient_ransac.h"
#include "algorithms/segment/cgal_region_growing.h"
#include "algorithms/segment/pcl_region_growing.h"
#include "algorithms/segment/region_growing.h"
#include "algorithms/segment/segment.h"

namespace castbench::segment {

const Registry<Segmenter>& Segmenters() {
  static const Registry<Segmenter> registry = [] {
    Registry<Segmenter> r("segment");
    r.Add("region_growing",
          "default: model-guided region growing on normals, plane vs cylinder selection, "
          "merging of adjacent regions of the same primitive, robust refit",
          std::make_unique<RegionGrowing>());
    r.Add("cgal_efficient_ransac", "CGAL Shape_detection Efficient_RANSAC, planes and cylinders",
          std::make_unique<CgalEfficientRansac>());
    r.Add("cgal_region_growing",
          "CGAL Shape_detection region growing, least-squares cylinders then planes",
          std::make_unique<CgalRegionGrowing>());
    r.Add("pcl_region_growing",
          "pcl::RegionGrowing (smoothness) + a PCL SAC plane/cylinder fit per region",
          std::make_unique<PclRegionGrowing>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::segment
