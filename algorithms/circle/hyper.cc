#include "algorithms/circle/hyper.h"

#include "algorithms/circle/algebraic.h"

namespace castbench::circle {

Result HyperFit(const Points2& points, const Options& options) {
  Normalized f;
  Result failed;
  if (!CheckInput(points, options, &f, &failed)) return failed;
  const Eigen::Vector3d m = MeanXYZ(f.points);
  Eigen::Matrix4d n;
  n << 8 * m[2], 4 * m[0], 4 * m[1], 2,  //
      4 * m[0], 1, 0, 0,                 //
      4 * m[1], 0, 1, 0,                 //
      2, 0, 0, 0;
  return FromAlgebraic(AlgebraicFitSvd(f.points, n), f, points, 0);
}

Result Hyper::Fit(const Points2& points, const Options& options) const {
  return HyperFit(points, options);
}

}  // namespace castbench::circle
