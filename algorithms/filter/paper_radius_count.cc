#include <algorithm>
#include <cmath>

#include "algorithms/filter/methods.h"
#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::filter {

Result PaperRadiusCount::Apply(const Points3& points, const Options& options) const {
  Result r;
  if (!CheckInput(points, options, &r)) return r;
  r.keep = FiniteMask(points);
  const double h = options.spacing > 0 ? options.spacing : spatial::EstimateSpacing(points);
  r.summary.spacing = h;
  if (!(h > 0)) {
    Finish(&r);
    r.summary.message = "fewer than 2 distinct finite points";
    return r;
  }
  const std::size_t k = static_cast<std::size_t>(std::max(options.paper_min_count, 1));
  // Formula 2, pooled over a strided sample: distances to the D_rmin nearest neighbours.
  std::vector<std::size_t> finite;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (r.keep[i]) finite.push_back(i);
  const double pilot = 8 * h;
  const spatial::Grid pilot_grid(points, pilot);
  const std::size_t m = std::min<std::size_t>(finite.size(), 4096);
  double sum = 0, sum2 = 0, count = 0;
  std::vector<double> d;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t i = finite[s * finite.size() / m];
    d.clear();
    pilot_grid.ForEachInBox(points[i], pilot, [&](int j) {
      if (static_cast<std::size_t>(j) != i) {
        const double dj = (points[j] - points[i]).norm();
        if (dj <= pilot) d.push_back(dj);
      }
      return true;
    });
    if (d.size() > k) {
      std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
      d.resize(k);
    }
    for (double x : d) {
      sum += x;
      sum2 += x * x;
      ++count;
    }
  }
  if (count < 2) {
    Finish(&r);
    r.summary.message = "no neighbours to estimate sigma_d";
    return r;
  }
  const double mu = sum / count;
  const double sigma = std::sqrt(std::max(sum2 / count - mu * mu, 0.0));
  r.summary.sigma_d = sigma;
  const double R = options.paper_sigma_factor * sigma, R2 = R * R;
  r.summary.radius = R;
  const int need = options.paper_min_count;
  const spatial::Grid grid(points, std::max(R, 1e-9));
  const std::vector<std::uint8_t> finite_mask = r.keep;
  spatial::ParallelFor(points.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      if (!finite_mask[i]) continue;
      int c = 0;  // formula 1: d_i < R, strict
      grid.ForEachInBox(points[i], R, [&](int j) {
        if (static_cast<std::size_t>(j) != i && (points[j] - points[i]).squaredNorm() < R2) ++c;
        return c < need;
      });
      r.keep[i] = c >= need ? 1 : 0;
    }
  });
  Finish(&r);
  return r;
}

}  // namespace castbench::filter
