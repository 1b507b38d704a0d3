// Taubin's circle fit (G. Taubin, "Estimation of planar curves, surfaces and nonplanar space
// curves defined by implicit equations", IEEE PAMI 13 (1991) 1115-1138): the algebraic
// distance normalised by its mean squared gradient. SVD form after Chernov (2010,
// section 5.9, TaubinSVD): on centred data D is eliminated and the fit is the smallest right
// singular vector of [(z - z̄)/(2 sqrt z̄), x, y].
#pragma once

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

class Taubin : public Fitter {
 public:
  Result Fit(const Points2& points, const Options& options) const override;
};

}  // namespace castbench::circle
