// PosePairs: the pose pairs of a session (handeye.h).
#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/handeye/handeye.h"

namespace castbench::handeye {

Termination PosePairs(const Input& input, const Options& options,
                      std::vector<Isometry3>* T_base_flange,
                      std::vector<Isometry3>* T_camera_target,
                      std::optional<calibration::Intrinsics>* intrinsics, std::string* why) {
  T_base_flange->clear();
  T_camera_target->clear();
  bool all_poses = !input.views.empty();
  for (const View& v : input.views) all_poses = all_poses && v.T_camera_target.has_value();
  for (const View& v : input.views) T_base_flange->push_back(v.T_base_flange);
  if (all_poses) {
    for (const View& v : input.views) T_camera_target->push_back(*v.T_camera_target);
    if (options.intrinsics) *intrinsics = options.intrinsics;
    return Termination::kConverged;
  }
  // Image points in every view: PnP with known or Zhang-calibrated intrinsics.
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    if (input.views[i].image.size() != input.model.size()) {
      *why = "view " + std::to_string(i) + " has " + std::to_string(input.views[i].image.size()) +
             " image points for " + std::to_string(input.model.size()) +
             " model points and no T_camera_target";
      return Termination::kInvalidInput;
    }
  }
  if (input.views.size() < 3) {
    *why = "hand-eye calibration needs at least 3 views (got " +
           std::to_string(input.views.size()) + ")";
    return Termination::kDegenerate;
  }
  calibration::Intrinsics K;
  if (options.intrinsics) {
    K = *options.intrinsics;
  } else {
    calibration::CameraProblem cp;
    cp.model = input.model;
    cp.width = input.width;
    cp.height = input.height;
    for (const View& v : input.views) cp.views.push_back(v.image);
    calibration::CameraOptions co;
    co.covariance = false;
    const calibration::CameraCalibration cc = calibration::CalibrateCamera(cp, options.model, co);
    if (!IsUsable(cc.termination)) {
      *why = "camera calibration of the session's images failed: " + cc.message;
      return cc.termination;
    }
    K = cc.intrinsics;
  }
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    const calibration::PlanarPose p =
        calibration::SolvePlanarPnP(K, input.model, input.views[i].image);
    if (!IsUsable(p.termination)) {
      *why = "view " + std::to_string(i) + ": PnP failed: " + p.message;
      return p.termination;
    }
    T_camera_target->push_back(p.T_camera_target);
  }
  *intrinsics = K;
  return Termination::kConverged;
}

}  // namespace castbench::handeye
