// Orthogonal-distance least squares for cylinders, and the points-only robust start shared by
// least_squares, robust_least_squares and ceres_lm.
//
// The start (no normals needed, reliable on 30-90 degree arcs where the principal components
// of the normals pick the wrong axis): on a seeded subsample of 1024 points, every direction
// of a Fibonacci grid over the hemisphere (300 directions, ~8 degrees apart) is scored on 192
// points by projecting them onto the perpendicular plane, fitting a circle (least median of
// squares over 16 three-point circles of 64 points, then algebraically (Kasa 1976) on the
// points within three median residuals) and taking the median geometric residual. The best
// five directions each become a cylinder (their circle refined geometrically: Kasa's fit is
// pulled toward small radii on short noisy arcs) that is refined by least squares on the
// subsample points within three median residuals, twice; the smallest median residual wins.
//
// The refinement: Levenberg-Marquardt (More 1978) on the residuals |(x - p) x a| - r with the
// minimal 5-parameter line-plus-radius update (the point moves in the plane perpendicular to
// the axis, the axis tilts about that point, the radius), in coordinates centred at the data
// centroid, analytic Jacobian, normal equations accumulated over the points.
#pragma once

#include <vector>

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

// Algebraic (Kasa) circle fit of 2-D points: algorithms/circle's kasa (normalised, QR). False
// if degenerate.
bool FitCircleKasa(const std::vector<Vec2>& q, Vec2* center, double* radius);

// Circle fit of P projected along `axis`; returns the cylinder with that axis.
bool CircleAlongAxis(const Points3& P, const Vec3& axis, Cylinder* out);

// The score the start minimises for one direction (diagnostics): the median geometric
// residual of the circle fitted to the projected subsample, coarse or fine variant.
double StartScore(const Points3& P, const Vec3& axis, std::uint64_t seed, bool coarse);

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
