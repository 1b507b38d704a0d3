// cv::calibrateCamera of OpenCV 4.6 (Debian 12), the peer of our `zhang` calibrator. The
// flags match the model: `zhang` -> CALIB_ZERO_TANGENT_DIST | CALIB_FIX_K3 (OpenCV has no
// skew parameter: it is always 0, so the skew Zhang's model estimates is reported as 0 and the
// message says so); `brown` -> k1 k2 p1 p2 k3 all free. OpenCV's own initialisation
// (initIntrinsicParams2D, which needs the image size: taken from the points' extent if
// unknown) and its LM. Standard deviations of the intrinsics from OpenCV's
// stdDeviationsIntrinsics (diagonal covariance only), corrected for OpenCV 4.6's denominator
// (points instead of residuals, opencv issue 19803; see the .cc). Points pass through float
// (OpenCV's calibrateCamera accepts only CV_32FC2/CV_32FC3), about 1e-7 relative.
#pragma once

#include "algorithms/calibration/camera_calibration.h"

namespace castbench::calibration {

class OpenCvCalibrateCamera : public CameraCalibrator {
 public:
  CameraCalibration Calibrate(const CameraProblem& problem, DistortionModel model,
                              const CameraOptions& options) const override;
};

class ZhangCalibrator : public CameraCalibrator {
 public:
  CameraCalibration Calibrate(const CameraProblem& problem, DistortionModel model,
                              const CameraOptions& options) const override {
    return CalibrateCamera(problem, model, options);
  }
};

}  // namespace castbench::calibration
