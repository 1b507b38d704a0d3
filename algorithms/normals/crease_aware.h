// crease_aware (ours): a normal that does not mix a face with the wall across an edge, at the
// cost of pca_cells. Offset neighbourhoods (choosing, among the neighbourhoods that contain a
// point, the one that fits best: Amenta & Kil's shifted neighbourhoods; the robust selection of
// Li et al., "Robust normal estimation for point clouds with sharp features", 2010) on the
// cell blocks of pca_cells:
//  1. A uniform grid of cubic cells (edge options.cell, else crease_cell_spacings = 2 point
//     spacings); every cell's block (its 3 x 3 x 3 cells) is fitted by PCA from per-cell
//     moments: centroid m_b, normal n_b, mean squared residual lambda_0,b.
//  2. Every block around a point's cell contains that cell. Point i takes the normal of the
//     block b among those 27 with the smallest lambda_0,b + (n_b . (p_i - m_b))^2: the plane
//     that fits its own points best and passes through p_i. A face point next to an edge has
//     blocks deeper in the face that hold no wall point; a wall point likewise. The point
//     keeps its own cell's block unless the best one scores at least 4 times lower (on a
//     smooth face the blocks fit about equally, and its own is centred on it).
// Exact on a plane (every block is). On a curved face mostly the own block (pca_cells at two
// thirds of its cell); where another is chosen, it is up to a cell and a half off the point,
// an error of about that offset over the radius. Orientation: Hoppe's propagation over the blocks
// (as pca_cells), then each point agrees with its chosen block; toward the viewpoint if given.
#pragma once

#include "algorithms/normals/normals.h"

namespace castbench::normals {

class CreaseAware final : public Estimator {
 protected:
  Termination Compute(const Points3& points, const Options& options, Result* r) const override;
  bool OrientsItself() const override { return true; }
};

}  // namespace castbench::normals
