// pcl_gicp: pcl::GeneralizedIterativeClosestPoint (Segal, Haehnel & Thrun, "Generalized-ICP",
// RSS 2009): plane-to-plane, each point's covariance from its 20 nearest neighbours, BFGS
// step, float. Source and target are both voxel samples (the covariances cost a k-NN search
// per target point). Anchoring and stages as pcl_icp; convergence is PCL's own test on the
// change of the transform (translation tolerance x extent, floored at 1e-5 mm and 1e-6 for
// the rotation: float resolution).
#pragma once

#include "algorithms/registration/registration.h"

namespace castbench::registration {

class PclGicp final : public Registrar {
 protected:
  Termination Compute(const Prepared& in, const Options& options, Result* r) const override;
};

}  // namespace castbench::registration
