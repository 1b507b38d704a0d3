// Calibration sessions: a planar target seen by a camera on the robot flange from N poses.
// JSON (DESIGN.md): {"image_size": [w, h], "model": [[X, Y, 0], ...] (target frame, mm),
//   "views": [{"T_base_flange": [16, row-major, mm], "image": [[u, v], ...]}]}
// A view may carry "T_camera_target" (16) instead of "image" (pose pairs: the hand-eye closed
// forms only). Zhang's folder format (Model.txt + data*.txt) is read into the same struct
// (no flange poses). Readers throw datasets::FormatError naming the file and the problem.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/types.h"

namespace castbench::datasets {

struct CalibrationView {
  std::optional<Isometry3> T_base_flange;    // the robot's reported flange pose
  std::optional<Isometry3> T_camera_target;  // given instead of (or besides) the image points
  Points2 image;                             // one per model point, same order; may be empty
};

struct CalibrationSession {
  int width = 0, height = 0;  // image size in pixels (0 if unknown)
  Points3 model;              // target points (mm, target frame, Z = 0)
  std::vector<CalibrationView> views;
};

// Session JSON (above). Validates: counts match, transforms rigid, values finite.
CalibrationSession ReadCalibrationSession(const std::string& path);
void WriteCalibrationSession(const CalibrationSession& s, const std::string& path);
// Zhang's format: DIR/Model.txt and DIR/data1.txt ... dataN.txt (inches in Zhang's files:
// read unchanged, units are the file's).
CalibrationSession ReadZhangFolder(const std::string& dir);

}  // namespace castbench::datasets
