#include <limits>

#include "algorithms/filter/methods.h"
#include "algorithms/spatial/grid.h"

namespace castbench::filter {

Result VoxelGrid::Apply(const Points3& points, const Options& options) const {
  Result r;
  if (!CheckInput(points, options, &r)) return r;
  const std::vector<std::uint8_t> finite = FiniteMask(points);
  r.keep.assign(points.size(), 0);
  double leaf = options.voxel;
  if (!(leaf > 0)) {
    const double h = options.spacing > 0 ? options.spacing : spatial::EstimateSpacing(points);
    r.summary.spacing = h;
    leaf = 2 * (h > 0 ? h : 1.0);
  }
  r.summary.radius = leaf;
  const spatial::Grid grid(points, leaf, &finite);
  const auto& order = grid.order();
  for (const auto& run : grid.runs()) {  // the non-empty voxels
    const std::uint32_t b = run.begin, e = run.end;
    Vec3 m = Vec3::Zero();
    for (std::uint32_t k = b; k < e; ++k) m += points[order[k]];
    m /= static_cast<double>(e - b);
    int best = order[b];
    double bd = std::numeric_limits<double>::infinity();
    for (std::uint32_t k = b; k < e; ++k) {
      const double dd = (points[order[k]] - m).squaredNorm();
      if (dd < bd || (dd == bd && order[k] < best)) {
        bd = dd;
        best = order[k];
      }
    }
    r.keep[best] = 1;
  }
  Finish(&r);
  return r;
}

}  // namespace castbench::filter
