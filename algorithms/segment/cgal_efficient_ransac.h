// cgal_efficient_ransac: CGAL Shape_detection::Efficient_RANSAC (Schnabel, Wahl, Klein 2007,
// "Efficient RANSAC for point-cloud shape detection") with plane and cylinder shapes on the working
// set: epsilon = the shared tolerance, cluster_epsilon = 3 working spacings, normal threshold
// cos(options.normal_angle_deg), min_points the scaled options.min_points, probability 0.01. Each
// shape's assigned points are one proposal of the shape's type.
#pragma once

#include "algorithms/segment/segment.h"

namespace castbench::segment {

class CgalEfficientRansac : public Segmenter {
 public:
  Result Segment(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::segment
