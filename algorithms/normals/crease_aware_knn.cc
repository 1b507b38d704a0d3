#include "algorithms/normals/crease_aware_knn.h"

#include <Eigen/Eigenvalues>

#include "algorithms/normals/internal.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::normals {

Termination CreaseAwareKnn::Compute(const Points3& P, const Options& options, Result* r) const {
  const internal::KnnPca g = internal::ComputeKnnPca(P, options.k, options.threads);
  const int k = g.k;
  r->curvature.assign(P.size(), 0.0);
  spatial::ParallelFor(P.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const int* nb = g.nbr.data() + i * k;
      const int count = g.count[i];
      // 2. The best-fitting neighbourhood through p_i; i's own first, so ties keep it.
      int best = -1;
      double best_score = 0;
      auto consider = [&](int j) {
        if (!g.ok[j]) return;
        const double d = g.normal[j].dot(P[i] - g.mean[j]);
        const double score = g.lambda0[j] / g.count[j] + d * d;
        if (best < 0 || score < best_score) {
          best = j;
          best_score = score;
        }
      };
      consider(static_cast<int>(i));
      for (int t = 0; t < count; ++t)
        if (nb[t] != static_cast<int>(i)) consider(nb[t]);
      if (best < 0) continue;
      const Vec3 n0 = g.normal[best], m0 = g.mean[best];
      // 3. Refit on i's neighbours that lie on that plane.
      double rad2 = 0;
      for (int t = 0; t < count; ++t) rad2 += (P[nb[t]] - g.mean[i]).squaredNorm();
      rad2 /= std::max(count, 1);
      const double tol = options.crease_sigmas * std::sqrt(g.lambda0[best] / g.count[best]) +
                         options.crease_band * std::sqrt(rad2);
      Vec3 s = Vec3::Zero();
      int m = 0;
      for (int t = 0; t < count; ++t) {
        const Vec3& q = P[nb[t]];
        if (std::fabs(n0.dot(q - m0)) <= tol) {
          s += q;
          ++m;
        }
      }
      Vec3 normal = n0;
      double curvature = g.curvature[best];
      if (m >= 3) {
        const Vec3 mean = s / m;
        Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
        for (int t = 0; t < count; ++t) {
          const Vec3& q = P[nb[t]];
          if (std::fabs(n0.dot(q - m0)) <= tol)
            C.selfadjointView<Eigen::Lower>().rankUpdate(Vec3(q - mean));
        }
        C = C.selfadjointView<Eigen::Lower>();
        if (C.trace() > 0) {
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
          es.computeDirect(C);
          const Vec3 ev = es.eigenvalues();
          if (ev(1) > 1e-14 * ev(2)) {
            normal = es.eigenvectors().col(0).normalized();
            curvature = std::max(ev(0), 0.0) / ev.sum();
          }
        }
      }
      r->normals[i] = normal;
      r->valid[i] = 1;
      r->curvature[i] = curvature;
    }
  });
  return Termination::kFeasible;
}

}  // namespace castbench::normals
