// RANSAC circle (Fischler & Bolles 1981): circles through random point triples, scored by
// the number of points within options.ransac_threshold of the circle (ties: the smaller
// truncated squared error, MSAC), adaptive stop at options.ransac_confidence or
// options.ransac_max_trials; the winner's inliers are refitted geometrically (hyper start,
// Levenberg-Marquardt) and re-collected once. Seeded: the same seed gives the same circle.
#pragma once

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

class Ransac : public Fitter {
 public:
  Result Fit(const Points2& points, const Options& options) const override;
};

// The circle through three points; false if they are (nearly) collinear.
bool Circumcircle(const Vec2& p, const Vec2& q, const Vec2& r, Circle2* out);

}  // namespace castbench::circle
