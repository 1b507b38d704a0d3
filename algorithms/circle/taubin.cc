#include "algorithms/circle/taubin.h"

#include <Eigen/SVD>
#include <cmath>

#include "algorithms/circle/algebraic.h"

namespace castbench::circle {

Result Taubin::Fit(const Points2& points, const Options& options) const {
  Normalized f;
  Result failed;
  if (!CheckInput(points, options, &f, &failed)) return failed;
  const Eigen::Vector3d mean = MeanXYZ(f.points);
  const double zmean = mean[2];
  const double s = 2 * std::sqrt(zmean);
  const Eigen::Index n = static_cast<Eigen::Index>(f.points.size());
  Eigen::MatrixXd m(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2 p = f.points[static_cast<std::size_t>(i)] - mean.head<2>();
    m.row(i) << (p.squaredNorm() - zmean) / s, p.x(), p.y();
  }
  // The centring above is exact up to rounding (the normalised points have mean zero); it is
  // repeated so the elimination of D is exact.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinV);
  const Eigen::Vector3d v = svd.matrixV().col(2);
  const double a = v[0] / s;
  Normalized g = f;
  g.centroid = f.centroid + f.scale * mean.head<2>();
  return FromAlgebraic(Eigen::Vector4d(a, v[1], v[2], -zmean * a), g, points, 0);
}

}  // namespace castbench::circle
