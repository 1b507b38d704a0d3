// Point normals by principal component analysis over the k nearest neighbours (Hoppe et al.
// 1992): the normal of a point is the eigenvector of the smallest eigenvalue of its
// neighbourhood's covariance. Consistent orientation: toward a viewpoint when one is given
// (a scanner sees the surface from its side); otherwise propagated along a minimum spanning
// tree of the k-neighbour graph with weights 1 - |n_i . n_j| (Hoppe's propagation), then the
// whole set flipped so that most normals point away from the centroid (outward on a convex
// part such as the outer face of a cylinder). Neighbours: exact k nearest on a uniform grid
// sized to the point density. Shared by the cylinder and hole families.
#pragma once

#include <optional>
#include <vector>

#include "algorithms/core/types.h"

namespace castbench::normals {

struct Options {
  int k = 16;                     // neighbours including the point itself; >= 3
  std::optional<Vec3> viewpoint;  // orient toward it if set
};

struct Estimate {
  Normals3 normals;               // unit normals; zero for points with a degenerate neighbourhood
  std::vector<double> curvature;  // surface variation lambda_min / (sum of lambdas)
};

// Throws std::invalid_argument for k < 3. Fewer than 3 points give zero normals.
Estimate EstimateNormals(const Points3& P, const Options& options = {});

}  // namespace castbench::normals
