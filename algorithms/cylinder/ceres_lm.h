// ceres_lm: orthogonal-distance least squares with Ceres Solver (Agarwal, Mierle et al.),
// Levenberg-Marquardt with tight tolerances, on a minimal line-plus-radius parametrisation:
// in the frame of the start (its axis along Z, its point at the origin) the axis is the line
// (x0, y0, 0) + s (a, b, 1) and the radius r: five parameters, well conditioned for any axis
// within ~60 degrees of the start. Residuals |(x - p) x u| - r, u = (a, b, 1)/|(a, b, 1)|,
// with an analytic Jacobian; without a robust loss all points go into ONE cost function (one
// Jacobian block, no per-residual-block overhead); with options.loss = kHuber / kCauchy
// (scale options.loss_scale, mm) every point is its own residual block with the loss.
// Start: the points-only robust start of least_squares.h (hemisphere direction search with
// algebraic circle fits on a subsample), so no normals are needed (NIST data) and short arcs
// (60-90 degrees) start on the right axis.
#pragma once

#include "algorithms/cylinder/fitter.h"

namespace castbench::cylinder {

class CeresLm : public Fitter {
 public:
  explicit CeresLm(Loss fixed_loss = Loss::kNone, bool override_loss = false)
      : fixed_loss_(fixed_loss), override_loss_(override_loss) {}
  Result Fit(const Points3& P, const Normals3* N, const Options& options) const override;

 private:
  Loss fixed_loss_;
  bool override_loss_;  // registered variants fix the loss, whatever the options say
};

}  // namespace castbench::cylinder
