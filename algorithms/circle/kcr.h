// The KCR (Kanatani-Cramér-Rao) lower bound for circle fits: for n points near a circle with
// independent isotropic Gaussian noise of standard deviation σ, the covariance of any
// unbiased estimate of (a, b, r) is at least σ² (Jᵀ J)⁻¹, where J is the Jacobian of the
// orthogonal distances d_i = |p_i - (a, b)| - r at the true circle: row i is (-u_i, -1) with
// u_i the unit vector from the centre to p_i (Chernov & Lesort, "Statistical efficiency of
// curve fitting algorithms", CSDA 47 (2004) 713-728; Chernov 2010, section 6.8). Only the
// points' directions from the centre matter, so true or noisy points give the same bound to
// first order.
#pragma once

#include <string>

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

struct KcrBound {
  bool valid = false;  // false for fewer than 3 points, a point at the centre, or all
                       // directions alike (Jᵀ J singular)
  std::string message;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (a, b, r), mm²
  double center_mse = -1;       // trace of the centre block: bound on E|ĉ - c|² (mm²)
  double radius_variance = -1;  // bound on E(r̂ - r)² (mm²)
};

KcrBound CircleKcr(const Points2& points, const Circle2& truth, double sigma);

}  // namespace castbench::circle
