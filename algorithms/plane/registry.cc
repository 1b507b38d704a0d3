// The plane family's methods, registered explicitly. Adding a method = one file pair and one
// line here; the conformance tests, accuracy runs and benchmarks pick it up by name.
#include <memory>

#include "algorithms/plane/fitter.h"
#include "algorithms/plane/least_squares.h"
#include "algorithms/plane/ransac.h"

namespace castbench::plane {

const Registry<Fitter>& Fitters() {
  static const Registry<Fitter> registry = [] {
    Registry<Fitter> r("plane");
    r.Add("least_squares",
          "orthogonal least squares: centroid + least singular vector of the centred points",
          std::make_unique<LeastSquares>());
    r.Add("ransac", "RANSAC on point triples (seeded, threshold), least-squares refit on inliers",
          std::make_unique<Ransac>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::plane
