// robust_least_squares (the default): least squares with a robust start and residual-based
// inlier selection. The points-only robust start of least_squares.h (hemisphere direction
// search with algebraic circle fits on a subsample), then rounds of: residuals of all points,
// scale = 1.4826 * MAD (median absolute deviation, Hampel 1974), inliers = points within
// options.mad_cutoff scales of the median residual, Levenberg-Marquardt least squares over
// the inliers; until the inlier set stops changing (at most 6 rounds). Without outliers and
// with Gaussian noise it keeps ~99.95 % of the points (cutoff 3.5) and is then the
// least-squares fit of those. Sets of fewer than 100 points are fitted without rejection
// (their median residual underestimates the noise: the fit absorbs it).
#pragma once

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

class RobustLeastSquares : public Fitter {
 public:
  Result Fit(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::cylinder
