// pca_knn: Hoppe, DeRose, Duchamp, McDonald, Stuetzle, "Surface reconstruction from
// unorganized points", SIGGRAPH 1992. The normal of a point is the eigenvector of the smallest
// eigenvalue of the covariance of its k nearest neighbours (the point included; exact k-NN on a
// uniform grid sized to the point density); curvature = lambda_0 / (lambda_0 + lambda_1 +
// lambda_2). Orientation: toward the viewpoint, else Hoppe's propagation over a minimum
// spanning tree of the k-neighbour graph, each component away from the centroid. The estimator
// the cylinder family used before the normals family existed; same results (the PCA loop now
// runs on options.threads, point by point, so the answer does not depend on them).
#pragma once

#include "algorithms/normals/normals.h"

namespace castbench::normals {

class PcaKnn final : public Estimator {
 protected:
  Termination Compute(const Points3& points, const Options& options, Result* r) const override;
  bool OrientsItself() const override { return true; }
};

}  // namespace castbench::normals
