#include "algorithms/normals/pca_knn.h"

#include "algorithms/normals/internal.h"

namespace castbench::normals {

Termination PcaKnn::Compute(const Points3& P, const Options& options, Result* r) const {
  internal::KnnPca g = internal::ComputeKnnPca(P, options.k, options.threads);
  r->normals = g.normal;
  r->valid = g.ok;
  r->curvature = g.curvature;
  if (options.viewpoint) {
    for (std::size_t i = 0; i < P.size(); ++i)
      if (r->normals[i].dot(*options.viewpoint - P[i]) < 0) r->normals[i] = -r->normals[i];
  } else {
    internal::OrientOverKnn(P, g, internal::Centroid(P), &r->normals);
  }
  return Termination::kFeasible;
}

}  // namespace castbench::normals
