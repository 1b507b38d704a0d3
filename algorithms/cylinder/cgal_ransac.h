// cgal_ransac: CGAL's Shape_detection::Efficient_RANSAC with Cylinder shapes (Schnabel, Wahl &
// Klein 2007): candidates from two points with normals drawn with octree-localised sampling,
// scored on a growing subset, accepted as a connected set of points within options.
// inlier_threshold mm whose normals deviate less than acos(0.9); the cylinder with the most
// assigned points is returned. CGAL does not refit a detected cylinder by least squares: its
// axis and radius come from the best minimal sample, so its accuracy follows the normals.
// CGAL draws from its default random generator (thread-local); it is reseeded from
// options.seed on every call so that runs repeat. Normals: the given ones, else PCA
// (algorithms/normals). Measured: ~100-1000x the Cramer-Rao bound (suite cylinder_arcs), 0.5-1.8
// deg on Table 2.
#pragma once

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

class CgalRansac : public Fitter {
 public:
  Result Fit(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::cylinder
