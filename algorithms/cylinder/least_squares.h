// Orthogonal-distance least squares for cylinders, and the points-only robust start shared by
// least_squares, robust_least_squares and ceres_lm.
//
// The start (no normals needed, reliable on 30-90 degree arcs where the principal components
// of the normals pick the wrong axis): on a seeded subsample, every direction of a Fibonacci
// grid over the hemisphere (500 directions, ~6.4 degrees apart) is scored on 256 points by
// projecting them onto the perpendicular plane, fitting a circle algebraically (Kasa 1976)
// and taking the median geometric residual; the best three directions are refined by a
// shrinking pattern search (to 0.05 degrees) on 1024 points with the circle refitted without
// the points beyond three median residuals. The winner's circle gives point and radius.
//
// The refinement: Levenberg-Marquardt (More 1978) on the residuals |(x - p) x a| - r with the
// minimal 5-parameter line-plus-radius update (the point moves in the plane perpendicular to
// the axis, the axis tilts about that point, the radius), in coordinates centred at the data
// centroid, analytic Jacobian, normal equations accumulated over the points.
#pragma once

#include <vector>

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

// Algebraic (Kasa) circle fit of 2-D points, centred for conditioning. False if degenerate.
bool FitCircleKasa(const std::vector<Vec2>& q, Vec2* center, double* radius);

// Circle fit of P projected along `axis`; returns the cylinder with that axis.
bool CircleAlongAxis(const Points3& P, const Vec3& axis, Cylinder* out);

// The robust points-only start described above. False if no direction gives a circle.
bool RobustStart(const Points3& P, std::uint64_t seed, Cylinder* out);

struct RefineReport {
  Termination termination = Termination::kNotRun;
  int iterations = 0;
  double cost = 0;  // sum of squared residuals at the end
};

// Levenberg-Marquardt over the points P[idx] (all points if idx is null), starting from *c.
RefineReport RefineLeastSquares(const Points3& P, const std::vector<int>* idx,
                                const Options& options, Cylinder* c);

// least_squares: the robust start, then least squares over all points (no rejection).
class LeastSquares : public Fitter {
 public:
  Result Fit(const Points3& P, const Normals3* N, const Options& options) const override;
};

}  // namespace castbench::cylinder
