// The hand-eye family (DESIGN.md, "One method family"): an eye-in-hand camera on the robot
// flange sees a target fixed in the robot base frame from N flange poses. Every method returns
//   T_flange_camera (X, the hand-eye transform) and T_base_target (Z, the target in the base),
// with, for every view i, T_base_flange_i * T_flange_camera * T_camera_target_i = T_base_target.
//
// Two formulations (both are solved by every method; the one it was written for is named):
// - AX = XB on relative motions (tsai, park, horaud, andreff, daniilidis and their OpenCV
//   peers): for views i < j, A = T_base_flange_j^-1 T_base_flange_i (the flange motion),
//   B = T_camera_target_j T_camera_target_i^-1 (the camera motion), A X = X B. All pairs
//   i < j are used. T_base_target is then the chordal mean of T_base_flange_i X T_camera_target_i
//   (rotation: the rotation nearest the sum; translation: the mean).
// - AX = ZB on absolute poses (shah, li, their OpenCV peers): A_i = T_base_flange_i,
//   B_i = T_camera_target_i^-1, A_i X = Z B_i.
// - ml (the default): maximum likelihood over every observed corner (see ml.h).
//
// The input is a whole session: the target's model points, and per view the reported flange
// pose with the image points and/or a measured T_camera_target. The closed forms use pose
// pairs: the views' T_camera_target when every view has one, otherwise a PnP pose per view
// from intrinsics (Options::intrinsics when given, else the camera family's Zhang calibration
// of the session's images).
//
// Degenerate input: fewer than 3 views, or motions all about parallel axes (or no rotation),
// is Termination::kDegenerate; non-finite or non-rigid transforms, mismatched counts and bad
// options are kInvalidInput. The transforms are then the identity, never NaN.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/calibration/camera_model.h"
#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::handeye {

struct View {
  Isometry3 T_base_flange = Isometry3::Identity();  // the robot's reported flange pose
  std::optional<Isometry3> T_camera_target;         // a measured target pose (pose pairs)
  Points2 image;  // one per model point, same order; may be empty when T_camera_target is set
};

struct Input {
  int width = 0, height = 0;  // image size in pixels (0 if unknown)
  Points3 model;              // target points, mm, target frame
  std::vector<View> views;
  // > 0: the model points are the centres of circles of this radius (mm; a circle grid), and
  // each image point is the centre of its circle's imaged ellipse, which lies off the
  // projected centre by the perspective. ml models that; the closed forms take the points as
  // they are (their PnP poses carry the bias).
  double circle_radius = 0;
};

struct Options {
  // ml: the noise it models. Pixel noise (px, per coordinate) and the robot's repeatability
  // as a Gaussian prior on a correction of each reported flange pose: translation (mm per
  // axis) and rotation (degrees per axis, in the flange frame). robot sigmas 0 = the flange
  // poses are taken as exact (no correction estimated).
  double pixel_sigma = 0.2;
  double robot_sigma_mm = 0.06;
  double robot_sigma_deg = 0.006;
  // The distortion model the intrinsics are estimated with (ml, and the Zhang start).
  calibration::DistortionModel model = calibration::DistortionModel::kBrown;
  // Known intrinsics (PnP for the closed forms; ml's start, still refined by ml).
  std::optional<calibration::Intrinsics> intrinsics;
  int max_iterations = 200;        // ml's LM iterations
  bool compute_covariance = true;  // ml: the covariance (Cramer-Rao bound) from the Jacobian
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  int iterations = -1;
  int motions = 0;           // relative motions used (AX = XB) or views (AX = ZB)
  double rms_px = -1;        // reprojection RMS over all corners (when images are given)
  double residual_deg = -1;  // RMS rotation residual of A X vs X B over all pairs i < j
  double residual_mm = -1;   // RMS translation residual of A X vs X B
  double seconds = 0;
};

struct Result {
  Isometry3 T_flange_camera = Isometry3::Identity();  // valid iff IsUsable(termination)
  Isometry3 T_base_target = Isometry3::Identity();
  // The intrinsics used or estimated (PnP start, ml's estimate); absent for pure pose pairs.
  std::optional<calibration::Intrinsics> intrinsics;
  // ml: the corrected flange poses, one per view (empty for the closed forms).
  std::vector<Isometry3> T_base_flange;
  // ml: covariance of T_flange_camera as [rotation (rad, a left perturbation
  // R = exp([w]x) R_hat), translation (mm)], and of the 10 intrinsics (fixed entries 0).
  bool has_covariance = false;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 10, 10> covariance_intrinsics = Eigen::Matrix<double, 10, 10>::Zero();
  Summary summary;
};

class Solver {
 public:
  virtual ~Solver() = default;
  // const and thread-safe.
  [[nodiscard]] virtual Result Solve(const Input& input, const Options& options) const = 0;
  // True for methods that need every view's image points (ml).
  virtual bool NeedsImages() const { return false; }
};

const Registry<Solver>& Solvers();

// The method the CLI and the reports use when none is named.
inline constexpr const char* kDefaultMethod = "ml";

// --- helpers shared by the methods, the tests and the evaluation --------------------------

using Mat3 = Eigen::Matrix3d;

// The rotation nearest M in the Frobenius norm (SVD, det +1).
Mat3 NearestRotation(const Mat3& M);
// Rotation angle of R in degrees, in [0, 180].
double AngleDeg(const Mat3& R);
// Rotation angle of a^-1 b in degrees and |t_a - t_b| in mm.
double RotationErrorDeg(const Isometry3& a, const Isometry3& b);
double TranslationErrorMm(const Isometry3& a, const Isometry3& b);
// True if T's linear part is a rotation within tol (orthonormal, det +1) and all entries
// finite with last row (0 0 0 1).
bool IsRigid(const Isometry3& T, double tol = 1e-6);

struct Motion {
  Isometry3 A, B;  // A X = X B
};
// All pairs i < j (see the top of this file).
std::vector<Motion> Motions(const std::vector<Isometry3>& T_base_flange,
                            const std::vector<Isometry3>& T_camera_target);

// kDegenerate with a reason if fewer than 3 views or the flange motions' rotation axes are
// all parallel (or no motion rotates more than 0.5 degree); kInvalidInput for non-finite or
// non-rigid poses or mismatched counts; kConverged otherwise.
Termination CheckPosePairs(const std::vector<Isometry3>& T_base_flange,
                           const std::vector<Isometry3>& T_camera_target, std::string* why);

// RMS residuals of A X vs X B over all pairs (degrees, mm).
void MotionResiduals(const std::vector<Isometry3>& T_base_flange,
                     const std::vector<Isometry3>& T_camera_target, const Isometry3& X,
                     double* rms_deg, double* rms_mm);
// Z = chordal mean of T_base_flange_i X T_camera_target_i.
Isometry3 AverageBaseTarget(const std::vector<Isometry3>& T_base_flange,
                            const std::vector<Isometry3>& T_camera_target, const Isometry3& X);
// Reprojection RMS (px) of the model through T_camera_target_i = (A_i X)^-1 Z.
double ReprojectionRms(const Input& input, const calibration::Intrinsics& K, const Isometry3& X,
                       const Isometry3& Z, const std::vector<Isometry3>* T_base_flange = nullptr);
// Translation of the rotation-fixed AX = XB problem: (R_A - I) t_X = R_X t_B - t_A, least
// squares over all motions.
Vec3 SolveTranslationAXXB(const std::vector<Motion>& motions, const Mat3& R_X);

// The pose pairs of a session (see the top of this file): fills T_base_flange and
// T_camera_target (one per view) and, when PnP was used, *intrinsics. Returns the Termination
// (kInvalidInput with *why when the session cannot give pose pairs).
Termination PosePairs(const Input& input, const Options& options,
                      std::vector<Isometry3>* T_base_flange,
                      std::vector<Isometry3>* T_camera_target,
                      std::optional<calibration::Intrinsics>* intrinsics, std::string* why);

}  // namespace castbench::handeye
