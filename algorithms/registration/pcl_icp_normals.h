// pcl_icp_normals: pcl::IterativeClosestPointWithNormals (Chen & Medioni, "Object modelling by
// registration of multiple range images", 1992), point-to-plane on the target's normals,
// linearised least-squares step (TransformationEstimationPointToPlaneLLS, Low 2004), float.
// Anchoring, samples and stages as pcl_icp.
#pragma once

#include "algorithms/registration/registration.h"

namespace castbench::registration {

class PclIcpNormals final : public Registrar {
 protected:
  Termination Compute(const Prepared& in, const Options& options, Result* r) const override;
};

}  // namespace castbench::registration
