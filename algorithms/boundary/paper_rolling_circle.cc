#include <cmath>

#include "algorithms/boundary/local_frame.h"
#include "algorithms/boundary/methods.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::boundary {

Result PaperRollingCircle::Detect(const Points3& P, const Normals3& N,
                                  const Options& options) const {
  Result r;
  if (!CheckInput(P, N, options, &r)) return r;
  r.boundary.assign(P.size(), 0);
  const double a = options.alpha, a2 = a * a;
  const spatial::Grid grid(P, a / 2);
  const internal::SameSurface same(options.same_surface_deg, options.same_surface_tolerance);
  spatial::ParallelFor(P.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<Vec2> Q;
    for (std::size_t i = lo; i < hi; ++i) {
      if (N[i].squaredNorm() == 0 || (options.decide && !(*options.decide)[i])) continue;
      Vec3 u, v;
      internal::Basis(N[i], &u, &v);
      internal::ProjectedNeighbourhood(grid, P, static_cast<int>(i), u, v, 2 * a, &Q, same);
      bool is_boundary = false;
      for (std::size_t j = 0; j < Q.size() && !is_boundary; ++j) {
        const Vec2 d = Q[j];  // p1 - p, with p at the origin
        const double S = d.norm();
        const double h2 = a2 / (S * S) - 0.25;
        if (h2 < 0) continue;  // numerically beyond 2 alpha
        const double H = std::sqrt(h2);
        const Vec2 perp(-d.y(), d.x());
        const Vec2 mid = 0.5 * d;
        for (const Vec2& c : {Vec2(mid + H * perp), Vec2(mid - H * perp)}) {  // p2, p3
          bool empty = true;
          for (std::size_t k = 0; k < Q.size(); ++k) {
            if (k == j) continue;
            if ((Q[k] - c).squaredNorm() <= a2) {
              empty = false;
              break;
            }
          }
          if (empty) {
            is_boundary = true;
            break;
          }
        }
      }
      r.boundary[i] = is_boundary ? 1 : 0;
    }
  });
  Finish(&r);
  return r;
}

}  // namespace castbench::boundary
