// Geometric (orthogonal-distance) circle fit: minimises sum (|p_i - c| - r)² by
// Levenberg-Marquardt (Ceres), started from the hyper fit; the maximum-likelihood estimate
// under isotropic Gaussian noise, which attains the KCR bound to leading order (Chernov
// 2010, ch. 4 and 7). Reproduces the example of W. Gander, G. Golub & R. Strebel,
// "Least-squares fitting of circles and ellipses", BIT 34 (1994) 558-578.
#pragma once

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

class Geometric : public Fitter {
 public:
  Result Fit(const Points2& points, const Options& options) const override;
};

// Levenberg-Marquardt on orthogonal distances from a given start circle.
Result GeometricFrom(const Points2& points, const Circle2& start, const Options& options);

}  // namespace castbench::circle
