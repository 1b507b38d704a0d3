// The registration family's methods, registered explicitly.
#include <memory>

#include "algorithms/registration/joint_ceres.h"
#include "algorithms/registration/pcl_gicp.h"
#include "algorithms/registration/pcl_icp.h"
#include "algorithms/registration/pcl_icp_normals.h"
#include "algorithms/registration/pose_prior.h"

namespace castbench::registration {

const Registry<Registrar>& Registrars() {
  static const Registry<Registrar> registry = [] {
    Registry<Registrar> r("registration");
    r.Add("pose_prior", "the priors unchanged: robot pose x hand-eye only",
          std::make_unique<PosePrior>());
    r.Add("pcl_icp",
          "pcl::IterativeClosestPoint, point-to-point, every view to the reference view, "
          "coarse to fine (float)",
          std::make_unique<PclIcp>());
    r.Add("pcl_icp_normals",
          "pcl::IterativeClosestPointWithNormals, point-to-plane (LLS), every view to the "
          "reference view, coarse to fine (float)",
          std::make_unique<PclIcpNormals>());
    r.Add("pcl_gicp",
          "pcl::GeneralizedIterativeClosestPoint, plane-to-plane (k = 20 covariances), every "
          "view to the reference view, coarse to fine (float)",
          std::make_unique<PclGicp>());
    r.Add("joint_ceres",
          "ours: all views jointly, point-to-plane between every overlapping pair, Huber loss, "
          "a robot-pose prior per view (Ceres LM); the splice at the prior-weighted average",
          std::make_unique<JointCeres>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::registration
