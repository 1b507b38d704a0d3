#include "algorithms/registration/pose_prior.h"

namespace castbench::registration {

Termination PosePrior::Compute(const Prepared&, const Options&, Result*) const {
  return Termination::kFeasible;  // r->T_base_camera already holds the priors
}

}  // namespace castbench::registration
