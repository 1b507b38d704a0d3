// The circle family's methods, registered explicitly. Adding a method = one file pair and one
// line here; the conformance tests, accuracy runs and benchmarks pick it up by name.
#include <memory>

#include "algorithms/circle/fitter.h"
#include "algorithms/circle/geometric.h"
#include "algorithms/circle/hyper.h"
#include "algorithms/circle/kasa.h"
#include "algorithms/circle/pratt.h"
#include "algorithms/circle/ransac.h"
#include "algorithms/circle/taubin.h"

namespace castbench::circle {

const Registry<Fitter>& Fitters() {
  static const Registry<Fitter> registry = [] {
    Registry<Fitter> r("circle");
    r.Add("geometric", "default: orthogonal-distance Levenberg-Marquardt (Ceres), hyper start",
          std::make_unique<Geometric>());
    r.Add("kasa", "Kasa 1976 algebraic fit, linear least squares (biased on short arcs)",
          std::make_unique<Kasa>());
    r.Add("pratt", "Pratt 1987 algebraic fit, B^2 + C^2 - 4AD = 1 (SVD)",
          std::make_unique<Pratt>());
    r.Add("taubin", "Taubin 1991 gradient-weighted algebraic fit (SVD)",
          std::make_unique<Taubin>());
    r.Add("hyper", "Al-Sharadqah & Chernov 2009 hyper-accurate algebraic fit, no O(sigma^2) bias",
          std::make_unique<Hyper>());
    r.Add("ransac", "RANSAC on point triples (seeded, threshold), geometric refit on inliers",
          std::make_unique<Ransac>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::circle
