// pcl_normal_estimation: pcl::NormalEstimationOMP (Rusu, "Semantic 3D object maps for everyday
// manipulation in human living environments", 2009, section 4.3; PCL's features module): PCA
// over the k nearest neighbours from a k-d tree (pcl::search::KdTree, FLANN), in float, with
// options.threads OpenMP threads. PCL's own orientation (toward its viewpoint) is replaced by
// the family's. NaN normals (degenerate neighbourhoods) are invalid points.
#pragma once

#include "algorithms/normals/normals.h"

namespace castbench::normals {

class PclNormalEstimation final : public Estimator {
 protected:
  Termination Compute(const Points3& points, const Options& options, Result* r) const override;
};

}  // namespace castbench::normals
