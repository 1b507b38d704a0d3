#include "algorithms/circle/pratt.h"

#include "algorithms/circle/algebraic.h"

namespace castbench::circle {

Result Pratt::Fit(const Points2& points, const Options& options) const {
  Normalized f;
  Result failed;
  if (!CheckInput(points, options, &f, &failed)) return failed;
  Eigen::Matrix4d n;
  n << 0, 0, 0, -2,  //
      0, 1, 0, 0,    //
      0, 0, 1, 0,    //
      -2, 0, 0, 0;
  return FromAlgebraic(AlgebraicFitSvd(f.points, n), f, points, 0);
}

}  // namespace castbench::circle
