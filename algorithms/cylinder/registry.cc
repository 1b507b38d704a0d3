// The cylinder family's methods, registered explicitly. Adding a method = one file pair and
// one line here; the conformance tests, accuracy runs and benchmarks pick it up by name.
#include <memory>

#include "algorithms/cylinder/ceres_lm.h"
#include "algorithms/cylinder/cgal_ransac.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/cylinder/least_squares.h"
#include "algorithms/cylinder/nlopt_minimum_zone.h"
#include "algorithms/cylinder/paper_gauss_newton.h"
#include "algorithms/cylinder/pcl_ransac.h"
#include "algorithms/cylinder/robust_least_squares.h"

namespace castbench::cylinder {

const Registry<Fitter>& Fitters() {
  static const Registry<Fitter> registry = [] {
    Registry<Fitter> r("cylinder");
    r.Add("robust_least_squares",
          "default: hemisphere direction search + circle fits, MAD inlier selection, LM least "
          "squares on the inliers",
          std::make_unique<RobustLeastSquares>());
    r.Add("least_squares", "the same robust start, then LM least squares over all points",
          std::make_unique<LeastSquares>());
    r.Add("paper_gauss_newton",
          "the paper's method: axis from PCA of the normals, circle fit, Gauss-Newton on "
          "formulas 5-8",
          std::make_unique<PaperGaussNewton>());
    r.Add("ceres_lm", "Ceres Levenberg-Marquardt, orthogonal distances, minimal line+radius",
          std::make_unique<CeresLm>());
    r.Add("ceres_lm_cauchy", "ceres_lm with a Cauchy loss (scale options.loss_scale)",
          std::make_unique<CeresLm>(Loss::kCauchy, true));
    r.Add("pcl_ransac", "PCL SACSegmentationFromNormals, SACMODEL_CYLINDER, RANSAC + refit",
          std::make_unique<PclRansac>());
    r.Add("cgal_ransac", "CGAL Shape_detection Efficient RANSAC, cylinder shapes",
          std::make_unique<CgalRansac>());
    r.Add("nlopt_minimum_zone",
          "minimum-zone (Chebyshev) cylinder, SLSQP exchange method from the LS fit",
          std::make_unique<NloptMinimumZone>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::cylinder
