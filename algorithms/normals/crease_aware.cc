#include "algorithms/normals/crease_aware.h"

#include "algorithms/normals/internal.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::normals {

namespace {
// A point keeps its own cell's block unless another fits at least this many times better
// (score below): on a smooth face the blocks fit about equally and the own one is centred on
// the point (pca_cells' accuracy at the smaller cell); a block that mixes a face with a wall
// has a residual of a good fraction of a spacing squared, against the noise for a clean one.
constexpr double kSwitch = 4;
}  // namespace

Termination CreaseAware::Compute(const Points3& P, const Options& options, Result* r) const {
  double cell = options.cell;
  if (!(cell > 0)) {
    r->summary.spacing = spatial::EstimateSpacing(P);
    cell = options.crease_cell_spacings * r->summary.spacing;
  }
  std::optional<internal::CellPca> c = internal::ComputeCellPca(P, cell, options.threads);
  if (!c) {
    r->summary.message = "no point spacing (all points coincide)";
    return Termination::kDegenerate;
  }
  if (!options.viewpoint) internal::OrientCells(internal::Centroid(P), &*c);
  r->curvature.assign(P.size(), 0.0);
  const auto& runs = c->grid().runs();
  const auto& order = c->grid().order();
  spatial::ParallelFor(
      runs.size(), options.threads,
      [&](std::size_t lo, std::size_t hi) {
        std::vector<int> cand;
        for (std::size_t k = lo; k < hi; ++k) {
          cand.clear();
          if (c->ok[k]) cand.push_back(static_cast<int>(k));  // its own block first: ties keep it
          c->grid().ForEachRunInBlock(k, [&](const spatial::Grid::Run& run) {
            const int u = static_cast<int>(&run - runs.data());
            if (u != static_cast<int>(k) && c->ok[u]) cand.push_back(u);
          });
          if (cand.empty()) continue;
          for (std::uint32_t t = runs[k].begin; t < runs[k].end; ++t) {
            const int i = order[t];
            int best = -1;
            double best_score = 0, own_score = -1;
            for (int b : cand) {
              const double d = c->normal[b].dot(P[i] - c->mean[b]);
              const double score = c->lambda0[b] + d * d;
              if (b == static_cast<int>(k)) own_score = score;
              if (best < 0 || score < best_score) {
                best = b;
                best_score = score;
              }
            }
            if (own_score >= 0 && own_score <= kSwitch * best_score) best = static_cast<int>(k);
            Vec3 n = c->normal[best];
            if (options.viewpoint && n.dot(*options.viewpoint - P[i]) < 0) n = -n;
            r->normals[i] = n;
            r->valid[i] = 1;
            r->curvature[i] = c->curvature[best];
          }
        }
      },
      256);
  return Termination::kFeasible;
}

}  // namespace castbench::normals
