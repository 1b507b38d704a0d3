// pcl_region_growing: pcl::RegionGrowing (smoothness constraint, Rabbani et al. 2006) on the
// working set's normals (k = options.normals_k neighbours, smoothness options.normal_angle_deg / 2,
// curvature threshold twice the 75th percentile of the curvature), then per cluster a PCL SAC fit:
// SACMODEL_PLANE (SACSegmentation) and SACMODEL_CYLINDER (SACSegmentationFromNormals), RANSAC with
// the shared tolerance; the plane when it holds 90 % of the cluster or more inliers than the
// cylinder, its inliers the proposal.
#pragma once

#include "algorithms/segment/segment.h"

namespace castbench::segment {

class PclRegionGrowing : public Segmenter {
 public:
  Result Segment(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::segment
