// The normals family's methods, registered explicitly.
#include <memory>

#include "algorithms/normals/cgal_jet.h"
#include "algorithms/normals/cgal_vcm.h"
#include "algorithms/normals/crease_aware.h"
#include "algorithms/normals/crease_aware_knn.h"
#include "algorithms/normals/pca_cells.h"
#include "algorithms/normals/pca_knn.h"
#include "algorithms/normals/pcl_normal_estimation.h"

namespace castbench::normals {

const Registry<Estimator>& Estimators() {
  static const Registry<Estimator> registry = [] {
    Registry<Estimator> r("normals");
    r.Add("pca_knn", "PCA over the k = 16 nearest neighbours (Hoppe 1992), MST-oriented",
          std::make_unique<PcaKnn>());
    r.Add("pca_cells",
          "PCA over the 3 x 3 x 3 block of 3-spacing grid cells, one normal per cell (threads)",
          std::make_unique<PcaCells>());
    r.Add("crease_aware",
          "ours: the best-fitting of the 27 blocks of 2-spacing cells around the point's cell "
          "that passes through it (no face/wall mixing at edges; threads)",
          std::make_unique<CreaseAware>());
    r.Add("crease_aware_knn",
          "ours: the best-fitting k-NN neighbourhood (k = 16) of a neighbour through the point, "
          "refit on the point's own neighbours on it (threads)",
          std::make_unique<CreaseAwareKnn>());
    r.Add("cgal_jet", "CGAL::jet_estimate_normals, degree-2 jet over k = 16 neighbours",
          std::make_unique<CgalJet>());
    r.Add("cgal_vcm",
          "CGAL::vcm_estimate_normals, Voronoi covariance, offset 4 and convolution 2 spacings",
          std::make_unique<CgalVcm>());
    r.Add("pcl_normal_estimation", "pcl::NormalEstimationOMP, k = 16 (k-d tree, float)",
          std::make_unique<PclNormalEstimation>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::normals
