// The normals family's methods, registered explicitly.
#include <memory>

#include "algorithms/normals/cgal_jet.h"
#include "algorithms/normals/cgal_vcm.h"
#include "algorithms/normals/crease_aware.h"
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
          "ours: the best-fitting neighbourhood through the point, refit on its inliers "
          "(no face/wall mixing at edges; threads)",
          std::make_unique<CreaseAware>());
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
