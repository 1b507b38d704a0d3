// The filter methods (one .cc each); see filter.h for what each does.
#pragma once

#include "algorithms/filter/filter.h"

namespace castbench::filter {

class Invalid final : public Filter {
 public:
  Result Apply(const Points3& points, const Options& options) const override;
};

// Ours: counting neighbours within R = radius_factor x spacing on a uniform grid (cell R), in
// parallel blocks; the same criterion as pcl_radius.
class GridRadius final : public Filter {
 public:
  Result Apply(const Points3& points, const Options& options) const override;
};

// Paper formulas 1-2 as written. D_r(p) = #{i : d_i < R} (the point itself not counted); p is
// discrete (removed) if D_r(p) < D_rmin = 50. R = 5 sigma_d. Formula 2 defines mu_d and
// sigma_d as the mean and standard deviation of the distances from p to "all points in the
// neighbourhood", which is circular (the neighbourhood is the sphere of radius R). Our reading:
// the neighbourhood is the D_rmin nearest neighbours, and mu_d, sigma_d are pooled over the
// cloud (every point of an evenly strided sample of up to 4096 points, its 50 nearest
// neighbours' distances): one global R. On a uniform surface sampling with spacing h the 50
// nearest lie within about 4h, sigma_d is about 0.94h and R about 4.7h, so an interior point
// has about 70 neighbours in R and a point on a straight border about 35: the filter as
// written removes border points (rims included), which the evaluation shows.
class PaperRadiusCount final : public Filter {
 public:
  Result Apply(const Points3& points, const Options& options) const override;
};

class PclStatistical final : public Filter {
 public:
  Result Apply(const Points3& points, const Options& options) const override;
};

class PclRadius final : public Filter {
 public:
  Result Apply(const Points3& points, const Options& options) const override;
};

class VoxelGrid final : public Filter {
 public:
  Result Apply(const Points3& points, const Options& options) const override;
};

}  // namespace castbench::filter
