#include "algorithms/filter/methods.h"
#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::filter {

Result GridRadius::Apply(const Points3& points, const Options& options) const {
  Result r;
  if (!CheckInput(points, options, &r)) return r;
  r.keep = FiniteMask(points);
  // The upper quartile of the nearest-neighbour distances, not the median: where overlapping
  // views are spliced their samples interleave and the median falls to the overlap's spacing
  // (0.085 mm on the 4-view casting, 0.15 mm per view), which made R too small for the parts
  // one view covers and dropped 25 % of the casting's points; the upper quartile (0.17 mm)
  // stays near one view's spacing. On one view it is 1 % above the median on the flat
  // specimen and about 20 % above on an oblique view of the casting (a slightly more lenient
  // filter there).
  const double h =
      options.spacing > 0 ? options.spacing : spatial::EstimateSpacing(points, 4096, 0.75);
  r.summary.spacing = h;
  if (!(h > 0)) {
    Finish(&r);
    r.summary.message = "fewer than 2 distinct finite points: nothing to count";
    return r;
  }
  const double R = options.radius_factor * h, R2 = R * R;
  r.summary.radius = R;
  const spatial::Grid grid(points, R);
  const int need = options.min_neighbors;
  std::vector<std::uint8_t> keep = r.keep;
  spatial::ParallelFor(points.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      if (!keep[i]) continue;
      int count = 0;
      grid.ForEachInBox(points[i], R, [&](int j) {
        if (static_cast<std::size_t>(j) != i && (points[j] - points[i]).squaredNorm() <= R2)
          ++count;
        return count < need;
      });
      r.keep[i] = count >= need ? 1 : 0;
    }
  });
  Finish(&r);
  return r;
}

}  // namespace castbench::filter
