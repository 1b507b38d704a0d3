// The hand-eye family's methods, registered explicitly. Adding a method = one file pair and
// one line here; the conformance tests, accuracy runs and benchmarks pick it up by name.
#include <memory>

#include "algorithms/handeye/methods.h"
#include "algorithms/handeye/ml.h"
#include "algorithms/handeye/opencv_peers.h"

namespace castbench::handeye {

const Registry<Solver>& Solvers() {
  static const Registry<Solver> registry = [] {
    Registry<Solver> r("hand-eye");
    r.Add("ml",
          "default: maximum likelihood over every corner (Ceres): intrinsics, T_flange_camera, "
          "T_base_target and a flange-pose correction per view with the robot's repeatability "
          "as its prior; started from shah and Zhang",
          std::make_unique<MaximumLikelihood>());
    r.Add("tsai", "Tsai-Lenz 1989, AX = XB: modified Rodrigues vectors, then translation",
          std::make_unique<Tsai>());
    r.Add("park", "Park-Martin 1994, AX = XB: rotation logs, (M^T M)^-1/2 M^T",
          std::make_unique<Park>());
    r.Add("horaud", "Horaud-Dornaika 1995, AX = XB: quaternion eigenvector, then translation",
          std::make_unique<Horaud>());
    r.Add("andreff", "Andreff et al. 1999, AX = XB: linear Kronecker system",
          std::make_unique<Andreff>());
    r.Add("daniilidis", "Daniilidis 1999, AX = XB: dual quaternions, one SVD",
          std::make_unique<Daniilidis>());
    r.Add("shah", "Shah 2013, AX = ZB: Kronecker product, SVD, then translations",
          std::make_unique<Shah>());
    r.Add("li", "Li et al. 2010, AX = ZB: one linear Kronecker system", std::make_unique<Li>());
    AddOpenCvPeers(&r);
    return r;
  }();
  return registry;
}

}  // namespace castbench::handeye
