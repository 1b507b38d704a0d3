// Synthetic calibration sessions (issue 11): a planar target (chessboard corners or a circle
// grid) fixed on the table, the camera on the robot flange (eye-in-hand), N robot poses that
// look at the target from varied angles.
//  - Views: azimuths stratified over the full circle (view k in [2 pi k/N, 2 pi (k+1)/N)),
//    tilts from the table normal uniform in [min_tilt, max_tilt], distance working_distance
//    +-15 %, the aim point jittered over the board and a roll about the optical axis up to
//    max_roll: the relative rotations between views have axes spread in all directions (no
//    two parallel), which hand-eye needs. A draw whose target does not lie wholly in the
//    image (with `margin` pixels) is drawn again.
//  - Image points: the camera model of algorithms/calibration/camera_model.h (zhang or brown
//    distortion) plus Gaussian pixel noise (pixel_sigma per coordinate). Chessboard points are
//    the projected corners; circle-grid points are the centres of the imaged ellipses (the
//    conic image of each circle, then distorted), which differ from the projected circle
//    centres by the perspective bias a real circle detector has.
//  - Flange poses: the true pose (camera pose times T_flange_camera^-1) and the reported one,
//    which carries the robot's absolute-accuracy error, a smooth systematic function of the
//    flange position (per axis RMS accuracy_mm and accuracy_deg; four random sinusoids per
//    component, wavelength about 800 mm: nearby poses err alike, as with kinematic-model
//    errors), and the repeatability noise, independent per pose (Gaussian, per-axis sigma
//    repeatability_mm, rotation vector per-axis sigma repeatability_deg). Rotation errors are
//    applied in the base frame: R_reported = exp(w) R_true, t_reported = t_true + e.
// Seeded: session `seed` draws from Rng(DeriveSeed(seed, "calibration-session", ...)).
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/calibration/camera_model.h"
#include "algorithms/core/types.h"
#include "algorithms/handeye/handeye.h"
#include "generators/scenes.h"

namespace castbench::generators {

enum class CalibrationTarget { kChessboard, kCircleGrid };

struct CalibrationSessionSpec {
  int views = 15;
  int cols = 11, rows = 8;      // corners (or circles) per row and per column: 88
  double pitch = 20;            // mm between neighbouring corners / circle centres
  double circle_diameter = 10;  // circle grid only, mm
  CalibrationTarget target = CalibrationTarget::kChessboard;
  calibration::Intrinsics intrinsics = DefaultIntrinsics(calibration::DistortionModel::kBrown);
  int width = 1280, height = 1024;
  double working_distance = 500;  // mm, camera to aim point
  double min_tilt_deg = 10, max_tilt_deg = 40;
  double max_roll_deg = 30;
  double margin_px = 10;
  double pixel_sigma = 0.2;
  double repeatability_mm = 0.06, repeatability_deg = 0.005;
  double accuracy_mm = 0.3, accuracy_deg = 0.03;
  double placement = 10;  // seeded placement of the target on the table: up to mm and degrees
  Isometry3 T_flange_camera = DefaultHandEye();

  // An RVC-like 1280 x 1024 camera, f about 1500 px, with the model's distortion.
  static calibration::Intrinsics DefaultIntrinsics(calibration::DistortionModel model);
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

struct CalibrationSessionData {
  CalibrationSessionSpec spec;
  std::uint64_t seed = 0;
  Points3 model;                         // target frame, Z = 0, mm
  std::vector<Points2> image;            // observed (with noise), one per model point
  std::vector<Points2> image_exact;      // noise-free
  std::vector<Isometry3> T_base_flange;  // reported by the robot
  std::vector<Isometry3> T_base_flange_true;
  std::vector<Isometry3> T_camera_target;           // true
  Isometry3 T_base_target = Isometry3::Identity();  // true
};

// Throws std::invalid_argument for a bad spec or a target that cannot be fitted in the image.
CalibrationSessionData GenerateCalibrationSession(const CalibrationSessionSpec& spec,
                                                  std::uint64_t seed);

// The session as the camera calibrators take it: the target's points, every view's observed
// image points and the image size.
inline calibration::CameraProblem CameraProblemOf(const CalibrationSessionData& s) {
  calibration::CameraProblem p;
  p.model = s.model;
  p.views = s.image;
  p.width = s.spec.width;
  p.height = s.spec.height;
  return p;
}

// The session as the hand-eye methods take it: the target's points, the image size, for a
// circle grid its circles' radius, and per view (the first `views`, all by default) the
// reported flange pose and the observed image points. No camera-target poses: the pose-pair
// methods need PnP poses from intrinsics of the caller's choosing.
inline handeye::Input HandEyeInputOf(const CalibrationSessionData& s,
                                     std::size_t views = static_cast<std::size_t>(-1)) {
  handeye::Input in;
  in.model = s.model;
  in.width = s.spec.width;
  in.height = s.spec.height;
  if (s.spec.target == CalibrationTarget::kCircleGrid)
    in.circle_radius = s.spec.circle_diameter / 2;
  for (std::size_t i = 0; i < std::min(views, s.image.size()); ++i) {
    handeye::View v;
    v.T_base_flange = s.T_base_flange[i];
    v.image = s.image[i];
    in.views.push_back(v);
  }
  return in;
}

// truth.json text: the spec's noise levels, intrinsics (model, K, distortion, the 10-parameter
// block), T_flange_camera, T_base_target and per view the true and reported T_base_flange and
// the true T_camera_target (4x4 row-major, mm).
std::string CalibrationTruthJson(const CalibrationSessionData& s);

// `castbench generate --scene calibration-session`: its parameters and the spec they give.
inline constexpr const char* kCalibrationSessionScene = "calibration-session";
const SceneInfo& CalibrationSessionScene();
CalibrationSessionSpec CalibrationSpecFromParams(const SceneParams& params);

}  // namespace castbench::generators
