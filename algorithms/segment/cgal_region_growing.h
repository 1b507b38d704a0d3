// cgal_region_growing: CGAL Shape_detection::Region_growing on the working set (K_neighbor_query, k
// = options.normals_k) with Least_squares_cylinder_fit_region seeded by
// Least_squares_cylinder_fit_sorting (radius in [min_radius, max_radius]) first, then
// Least_squares_plane_fit_region with its sorting on the points left over; distance the shared
// tolerance, angle options.normal_angle_deg. Cylinders go first: a plane pass first cuts every
// cylinder into planar strips as wide as the tolerance allows (sagitta w^2 / 8r).
#pragma once

#include "algorithms/segment/segment.h"

namespace castbench::segment {

class CgalRegionGrowing : public Segmenter {
 public:
  Result Segment(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::segment
