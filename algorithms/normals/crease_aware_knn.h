// crease_aware_knn (ours): a normal that does not mix a face with the wall across an edge.
// Offset neighbourhoods (the idea of choosing, among the neighbourhoods that contain a point,
// the one that fits best, as in the "shifted neighbourhoods" of Amenta & Kil and the robust
// selection of Li et al., "Robust normal estimation for point clouds with sharp features",
// 2010), done cheaply with the k-NN PCA that pca_knn computes anyway:
//  1. PCA over the k nearest neighbours of every point (mean m_j, normal n_j, lambda_0,j).
//  2. For point i, among the neighbourhoods of i and of its k nearest neighbours j, take the
//     one with the smallest score lambda_0,j / count_j + (n_j . (p_i - m_j))^2: the plane that
//     fits its own points best (a face point next to an edge has neighbours deeper in the face
//     whose neighbourhoods hold no wall) and passes through p_i.
//  3. Refit on i's own neighbours within t = crease_sigmas x RMS residual of that plane +
//     crease_band x the RMS radius of i's neighbourhood of it: the plane's inliers, centred on
//     i, so the normal is i's own (curved faces keep pca_knn's accuracy), without the wall.
//     Fewer than 3 inliers or collinear ones: the chosen plane's normal.
// Exact on a plane (every neighbourhood is exact). Cost: one k-NN and two 3 x 3 eigen
// problems per point, in parallel. Orientation: the family's cell propagation (normals.h).
#pragma once

#include "algorithms/normals/normals.h"

namespace castbench::normals {

class CreaseAwareKnn final : public Estimator {
 protected:
  Termination Compute(const Points3& points, const Options& options, Result* r) const override;
};

}  // namespace castbench::normals
