// pcl_icp: pcl::IterativeClosestPoint (Besl & McKay, "A method for registration of 3-D
// shapes", PAMI 1992), point-to-point, SVD step (Arun et al. 1987), float. Every view is
// aligned to the reference view (which keeps its prior): its voxel samples against the
// reference's points at half the sample size, coarse to fine (pcl_util.h).
#pragma once

#include "algorithms/registration/registration.h"

namespace castbench::registration {

class PclIcp final : public Registrar {
 protected:
  Termination Compute(const Prepared& in, const Options& options, Result* r) const override;
};

}  // namespace castbench::registration
