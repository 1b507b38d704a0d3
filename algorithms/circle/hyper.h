// The hyper-accurate algebraic circle fit (A. Al-Sharadqah & N. Chernov, "Error analysis
// for circle fitting algorithms", Electronic J. Statistics 3 (2009) 886-911): the
// normalisation N = 2 N_Taubin - N_Pratt removes the essential bias to second order, so the
// estimate has no O(σ²) bias at all. SVD form (HyperSVD, Chernov's reference code).
#pragma once

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

class Hyper : public Fitter {
 public:
  Result Fit(const Points2& points, const Options& options) const override;
};

// Convenience for other methods (geometric, ransac): the hyper fit, or its failure.
Result HyperFit(const Points2& points, const Options& options);

}  // namespace castbench::circle
