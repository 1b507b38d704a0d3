// The camera calibrators, registered explicitly (DESIGN.md, "One method family").
#include <memory>

#include "algorithms/calibration/camera_calibration.h"
#include "algorithms/calibration/opencv_calibrate_camera.h"

namespace castbench::calibration {

const Registry<CameraCalibrator>& CameraCalibrators() {
  static const Registry<CameraCalibrator> registry = [] {
    Registry<CameraCalibrator> r("camera");
    r.Add("zhang",
          "default: Zhang's closed form (normalised DLT homographies, B = K^-T K^-1, radial LS) "
          "then Ceres LM over every corner",
          std::make_unique<ZhangCalibrator>());
    r.Add("opencv_calibrate_camera",
          "OpenCV 4.6 cv::calibrateCamera with the model's flags (no skew: OpenCV has none)",
          std::make_unique<OpenCvCalibrateCamera>());
    return r;
  }();
  return registry;
}

}  // namespace castbench::calibration
