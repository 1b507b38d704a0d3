// ml: maximum likelihood hand-eye calibration over every observed corner (ours; the
// formulation of e.g. Strobl & Hirzinger, "Optimal hand-eye calibration", IROS 2006, and
// Tabb & Ahmad Yousef's reprojection-error robot-world hand-eye, MVA 2017, extended with the
// robot's repeatability as a prior). Unknowns, solved together by Ceres Levenberg-Marquardt:
// - the intrinsics (camera_model.h's 10-parameter block; the parameters options.model does
//   not have are held at zero),
// - X = T_flange_camera and Z = T_base_target (unit quaternion on Ceres' EigenQuaternion
//   manifold + translation),
// - per view a correction (w, u) of the reported flange pose: R_true = R_reported exp([w]x),
//   t_true = t_reported + u, with the Gaussian prior w ~ N(0, robot_sigma_deg^2 I) and
//   u ~ N(0, robot_sigma_mm^2 I) (omitted when the robot sigmas are 0).
// Residuals: (project(K, (F_i X)^-1 Z P_k) - uv_ik) / pixel_sigma for every corner, and the
// prior's whitened (w, u). The start: the session's PnP pose pairs (Zhang intrinsics from the
// camera family unless options.intrinsics is given) and the shah closed form.
// Covariance (ceres::Covariance, dense SVD) of the whitened problem, (J^T J)^-1 at the optimum:
// the Cramer-Rao bound when the noise is as modelled. Needs image points in every view; pose
// pairs only -> kInvalidInput.
#pragma once

#include "algorithms/handeye/handeye.h"

namespace castbench::handeye {

class MaximumLikelihood final : public Solver {
 public:
  Result Solve(const Input& input, const Options& options) const override;
  bool NeedsImages() const override { return true; }
};

}  // namespace castbench::handeye
