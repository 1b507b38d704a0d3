// Pratt's circle fit (V. Pratt, "Direct least-squares fitting of algebraic surfaces",
// Computer Graphics 21 (1987) 145-152): algebraic fit under B² + C² - 4 A D = 1, which makes
// it invariant and far less biased than Kasa's. SVD form after Chernov (2010, section 5.5).
#pragma once

#include "algorithms/circle/fitter.h"

namespace castbench::circle {

class Pratt : public Fitter {
 public:
  Result Fit(const Points2& points, const Options& options) const override;
};

}  // namespace castbench::circle
