// Kasa's circle fit (I. Kasa, "A circle fitting procedure and its error analysis", IEEE
// Trans. Instrum. Meas. 25 (1976) 8-14; also Delogne 1972): linear least squares on
// x² + y² + B x + C y + D = 0. Fast and exact on noise-free points, but heavily biased
// towards small radii on short arcs (Chernov 2010, section 5.3).
#pragma once

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

class Kasa : public Fitter {
 public:
  Result Fit(const Points2& points, const Options& options) const override;
};

}  // namespace castbench::circle
