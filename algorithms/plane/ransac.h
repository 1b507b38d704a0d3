// RANSAC plane (Fischler & Bolles 1981): planes through random triples of points, scored by
// the number of points within options.ransac_threshold (ties: the smaller truncated squared
// error, as in MSAC, Torr & Zisserman 2000); trials stop adaptively at
// options.ransac_confidence or options.ransac_max_trials; the winner is refitted by least
// squares on its inliers, and the inliers re-collected once. Seeded: the same seed gives
// the same plane.
#pragma once

#include "algorithms/plane/fitter.h"

namespace castbench::plane {

class Ransac : public Fitter {
 public:
  Result Fit(const Points3& points, const Options& options) const override;
};

}  // namespace castbench::plane
