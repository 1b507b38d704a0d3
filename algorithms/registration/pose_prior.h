// pose_prior: the robot's poses and the hand-eye calibration only, T_base_camera =
// T_base_flange * T_flange_camera as reported (the baseline every method must beat on the
// views' relative poses, and the limit of the absolute placement: the priors' average).
#pragma once

#include "algorithms/registration/registration.h"

namespace castbench::registration {

class PosePrior final : public Registrar {
 protected:
  Termination Compute(const Prepared& in, const Options& options, Result* r) const override;
  bool UsesData() const override { return false; }
};

}  // namespace castbench::registration
