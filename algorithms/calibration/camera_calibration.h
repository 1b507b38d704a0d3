// Camera intrinsics from views of a planar target, and the planar pose of one view.
//
// CalibrateCamera (the `zhang` calibrator) follows Z. Zhang, "A flexible new technique for
// camera calibration", MSR-TR-98-71 (1998/2008), exactly:
//  1. one homography per view, target plane (X, Y) -> pixel, by the normalised DLT (Hartley
//     1997: both point sets centred and scaled to mean distance sqrt 2);
//  2. the symmetric B = K^-T K^-1 from V b = 0 (two rows per view, his eq. 8-9), solved by SVD
//     on homographies of pre-normalised pixel coordinates (the pixel frame is centred and
//     scaled by the image extent first, so V is well conditioned; K is mapped back);
//     model `brown` adds the skew-free row gamma = 0 (his section 3.1, two-view case);
//  3. K from B (his appendix B), R and t per view from K^-1 H, R made orthonormal by SVD;
//  4. k1, k2 by linear least squares over every corner (his eq. 13, written with the skew);
//  5. maximum likelihood: Levenberg-Marquardt (Ceres) over every corner's reprojection error,
//     intrinsics shared, one pose (angle-axis, translation) per view (his eq. 14), with the
//     parameters the model does not have held at zero (zhang: p1 p2 k3; brown: skew).
// The covariance of the intrinsics is (J^T J)^-1 sigma^2 from the Jacobian at the optimum
// (Ceres' Covariance; the Cramer-Rao bound of the problem when the pixel noise is Gaussian
// with that sigma), sigma being options.pixel_sigma if given, else the residual estimate
// sqrt(2 cost / (residuals - free parameters)).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "algorithms/calibration/camera_model.h"
#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::calibration {

// One planar target seen in several views: `model` (target frame, Z = 0, any length unit) and
// per view one image point (pixels) per model point, in the same order.
struct CameraProblem {
  Points3 model;
  std::vector<Points2> views;
  int width = 0, height = 0;  // image size in pixels; 0 = unknown (then taken from the points)
};

struct CameraOptions {
  int max_iterations = 200;  // LM iterations
  double tolerance = 1e-15;  // LM relative cost and parameter tolerance
  bool refine = true;        // false: the closed form only (steps 1-4)
  bool covariance = true;    // compute the intrinsics' covariance
  double pixel_sigma = -1;   // > 0: the known pixel noise; else estimated from residuals
  bool IsValid(std::string* why) const;
};

using IntrinsicsCovariance = Eigen::Matrix<double, kIntrinsicsSize, kIntrinsicsSize>;

struct CameraCalibration {
  Intrinsics intrinsics;                   // valid iff IsUsable(termination)
  std::vector<Isometry3> T_camera_target;  // one per view
  std::vector<double> view_rms_px;         // reprojection RMS per view
  double rms_px = -1;                      // reprojection RMS over all corners (per coordinate
                                           // pair: sqrt(mean |uv - observed|^2))
  Termination termination = Termination::kNotRun;
  std::string message;
  int iterations = -1;
  double seconds = 0;
  // Covariance of the 10-parameter block (camera_model.h layout); rows and columns of
  // parameters the model holds fixed are zero. has_covariance false if not computed or the
  // Jacobian is rank deficient.
  bool has_covariance = false;
  IntrinsicsCovariance covariance = IntrinsicsCovariance::Zero();
  std::array<double, kIntrinsicsSize> stddev{};  // sqrt of the diagonal
};

// Zhang's method (above). Never throws for bad data: kInvalidInput (counts, non-finite values,
// a model not in Z = 0, fewer than 4 points or 3 views (2 for `brown`, whose skew is fixed)),
// kDegenerate (collinear model, target planes all parallel, B not positive definite).
CameraCalibration CalibrateCamera(const CameraProblem& problem, DistortionModel model,
                                  const CameraOptions& options = {});

// Parameters a model estimates (the others are held at zero).
bool IsFree(DistortionModel model, int index);
std::string ToString(DistortionModel model);
// "zhang" | "brown"; false for anything else.
bool ParseDistortionModel(const std::string& text, DistortionModel* model);

// The pose of the target in one view, intrinsics known: the homography of the undistorted
// normalised points (normalised DLT), decomposed and made a rotation by SVD, then refined by
// Ceres LM over the reprojection error through the full distortion model. kDegenerate for
// fewer than 4 points, a collinear model or a singular homography; kInvalidInput for
// non-finite values, mismatched counts or a model not in Z = 0.
struct PlanarPose {
  Isometry3 T_camera_target = Isometry3::Identity();
  double rms_px = -1;
  Termination termination = Termination::kNotRun;
  std::string message;
};
PlanarPose SolvePlanarPnP(const Intrinsics& intrinsics, const Points3& model, const Points2& image);

// Helpers shared by the calibrators and the tests.
// The normalised DLT homography mapping src -> dst (3x3, H(2,2) = 1 when nonzero); false if
// fewer than 4 points or the points are degenerate (collinear, rank < 8).
bool Homography(const Points2& src, const Points2& dst, Eigen::Matrix3d* H);
// Reprojection RMS of one view.
double ReprojectionRms(const Intrinsics& intrinsics, const Isometry3& T_camera_target,
                       const Points3& model, const Points2& image);
// Undistorts a pixel to normalised camera coordinates (x, y) by Newton's method on the
// distortion map; false if it does not converge (far outside the calibrated field).
bool UndistortToNormalised(const Intrinsics& intrinsics, const Vec2& pixel, Vec2* xy);

// The camera calibrators, side by side: `zhang` (CalibrateCamera) and
// `opencv_calibrate_camera` (cv::calibrateCamera of OpenCV 4.6 with the model's flags).
class CameraCalibrator {
 public:
  virtual ~CameraCalibrator() = default;
  [[nodiscard]] virtual CameraCalibration Calibrate(const CameraProblem& problem,
                                                    DistortionModel model,
                                                    const CameraOptions& options) const = 0;
};

const Registry<CameraCalibrator>& CameraCalibrators();
inline constexpr const char* kDefaultCameraMethod = "zhang";

}  // namespace castbench::calibration
