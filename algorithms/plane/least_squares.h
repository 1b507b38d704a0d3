// Orthogonal-distance least-squares plane (total least squares): the plane through the
// centroid whose normal is the eigenvector of the smallest eigenvalue of the centred scatter
// matrix (Pearson 1901; Shakarji 1998, "Least-squares fitting algorithms of the NIST
// algorithm testing system", J. Res. NIST 103(6)), computed as the least right singular
// vector of the centred n x 3 point matrix (Eigen JacobiSVD): centring first avoids the
// cancellation of large coordinate offsets, and the SVD avoids squaring the condition.
#pragma once

#include <vector>

#include "algorithms/plane/fitter.h"

namespace castbench::plane {

// The least-squares plane of points[indices] (every point if indices is null). Reports
// kDegenerate when the points are identical or collinear to working precision. Does not check
// for NaN (CheckInput does).
Result FitLeastSquaresPlane(const Points3& points, const std::vector<int>* indices = nullptr);

class LeastSquares : public Fitter {
 public:
  Result Fit(const Points3& points, const Options& options) const override;
};

}  // namespace castbench::plane
