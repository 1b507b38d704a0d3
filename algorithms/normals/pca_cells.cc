#include "algorithms/normals/pca_cells.h"

#include "algorithms/normals/internal.h"

namespace castbench::normals {

Termination PcaCells::Compute(const Points3& P, const Options& options, Result* r) const {
  std::optional<internal::CellPca> c = internal::ComputeCellPca(
      P, options.cell, options.threads, &r->summary.spacing, options.cells_grid);
  if (!c) {
    r->summary.message = "no point spacing (all points coincide)";
    return Termination::kDegenerate;
  }
  if (!options.viewpoint) internal::OrientCells(internal::Centroid(P), &*c);
  r->curvature.assign(P.size(), 0.0);
  const auto& runs = c->grid().runs();
  const auto& order = c->grid().order();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!c->ok[k]) continue;
    for (std::uint32_t t = runs[k].begin; t < runs[k].end; ++t) {
      const int i = order[t];
      Vec3 ni = c->normal[k];
      if (options.viewpoint && ni.dot(*options.viewpoint - P[i]) < 0) ni = -ni;
      r->normals[i] = ni;
      r->valid[i] = 1;
      r->curvature[i] = c->curvature[k];
    }
  }
  return Termination::kFeasible;
}

}  // namespace castbench::normals
