// pcl_ransac: PCL's pcl::SACSegmentationFromNormals with SACMODEL_CYLINDER and SAC_RANSAC
// (Rusu & Cousins 2011): minimal samples of two points with normals, inliers within
// options.inlier_threshold mm (the distance mixes 0.9 x point distance and 0.1 x normal angle,
// PCL's normal-distance weight), radius limited to [min_radius, max_radius], then PCL's own
// least-squares refinement of the coefficients on the inliers. PCL works in float: the cloud
// is centred on its centroid first so offsets of ~1000 mm do not cost digits, but the answer
// is still only float-accurate (~1e-5 relative). PCL seeds its sampler with a fixed constant
// (options.seed is not used), so runs are repeatable. Normals: the given ones, else PCA over
// options.normals_k neighbours (algorithms/normals).
#pragma once

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

class PclRansac : public Fitter {
 public:
  Result Fit(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::cylinder
