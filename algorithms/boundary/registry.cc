// The boundary family's methods, registered explicitly.
#include <memory>

#include "algorithms/boundary/methods.h"

namespace castbench::boundary {

const Registry<Detector>& Detectors() {
  static const Registry<Detector> registry = [] {
    Registry<Detector> r("boundary");
    r.Add("sweep_rolling_circle",
          "ours: the rolling circle's exact answer by octant prefilter + angular sweep, threads",
          std::make_unique<SweepRollingCircle>());
    r.Add("sweep_rolling_band",
          "ours: the rolling circle's points plus those an empty disc passes within 0.75 "
          "spacing of",
          std::make_unique<SweepRollingBand>());
    r.Add("paper_rolling_circle",
          "paper formulas 3-4 as written (alpha = 1 mm, tangent-plane projections within 2 alpha)",
          std::make_unique<PaperRollingCircle>());
    r.Add("pcl_angle", "pcl::BoundaryEstimation, k = 30, angle criterion pi/2",
          std::make_unique<PclAngle>());
    r.Add("cgal_alpha_shape",
          "CGAL Alpha_shape_2 (alpha = 1 mm squared) on per-tile tangent-plane projections",
          std::make_unique<CgalAlphaShape>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::boundary
