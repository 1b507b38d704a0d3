// pca_cells: the boundary family's tangent normals (moved here). A uniform grid of cubic cells
// (edge options.cell, default 3 point spacings); the normal of every point of a cell is the
// smallest-eigenvalue eigenvector of the scatter of the points in the 3 x 3 x 3 block of cells
// around it (PCA as in Hoppe et al. 1992, on a fixed-size block instead of the k nearest), from
// per-cell moments, so the cost is per cell, not per point. A block with fewer than 3 points or
// collinear points gives no normal. Orientation: toward the viewpoint per point, else Hoppe's
// propagation over the cells' block adjacency (each component away from the centroid).
// CellNormals() in normals.h is the same estimate with the old sign rule.
#pragma once

#include "algorithms/normals/normals.h"

namespace castbench::normals {

class PcaCells final : public Estimator {
 protected:
  Termination Compute(const Points3& points, const Options& options, Result* r) const override;
  bool OrientsItself() const override { return true; }
};

}  // namespace castbench::normals
