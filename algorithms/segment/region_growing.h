// region_growing (ours): region growing on the working set's normals guided by a fitted model
// (Rabbani et al. 2006, "Segmentation of point clouds using smoothness constraint", with the
// model test of Vosselman et al. 2004). Seeds in ascending curvature. The first model is the
// seed's tangent plane; a neighbour joins when its normal is within options.normal_angle_deg of
// its parent's, it lies within epsilon of the region's primitive and its normal is within
// options.normal_angle_deg of the primitive's. The primitive is refitted whenever the region
// doubles, and when the growth stalls on a model fitted to under 90 % of the region (then the
// border is rescanned), with model selection plane vs cylinder (FitBest: the plane while it
// fits within the noise, the cylinder when it cuts the plane's RMS by a tenth). Then adjacent
// regions (points within three working spacings) of the same primitive type whose union fits
// as well as the worse of the two (RMS within 1.25 x, normals/axes within 2 degrees, radii
// within 5 %) are merged, largest adjacency first.
#pragma once

#include "algorithms/segment/segment.h"

namespace castbench::segment {

class RegionGrowing : public Segmenter {
 public:
  Result Segment(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::segment
