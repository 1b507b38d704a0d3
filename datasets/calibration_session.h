// Calibration sessions: a planar target seen by a camera on the robot flange from N poses.
// JSON (DESIGN.md): {"image_size": [w, h], "model": [[X, Y, 0], ...] (target frame, mm),
//   "views": [{"T_base_flange": [16, row-major, mm], "image": [[u, v], ...]}]}
// A circle grid's session adds "circle_diameter" (mm): its model points are the circles'
// centres and its image points the centres of their imaged ellipses.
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
  double circle_diameter = 0;  // > 0: a circle grid (see above); 0: corners
};

// Session JSON (above). Validates, naming the file and the field (views[3].image[5]): the
// JSON parses, "model" has at least 4 finite points [X, Y] or [X, Y, Z], "views" at least 3,
// each view an "image" with one finite [u, v] per model point and/or a "T_camera_target";
// transforms 16 finite numbers, rigid (R^T R = I within 1e-6, det R = +1 within 1e-6, last row
// 0 0 0 1); "image_size" (optional) two positive integers.
CalibrationSession ReadCalibrationSession(const std::string& path);
void WriteCalibrationSession(const CalibrationSession& s, const std::string& path);
// Zhang's format: DIR/Model.txt and DIR/data1.txt ... dataN.txt (inches in Zhang's files:
// read unchanged, units are the file's).
CalibrationSession ReadZhangFolder(const std::string& dir);

// The session JSON as text (the writer's format; 17 significant digits, round-trips).
std::string CalibrationSessionJson(const CalibrationSession& s);

// The TCP file: {"views": [{"T_base_flange": [16]}]}, at least 3 rigid poses (other view
// fields are ignored). Throws FormatError naming the file and field.
std::vector<Isometry3> ReadFlangePoses(const std::string& path);

// Either reader by what `path` is: a directory -> ReadZhangFolder, else ReadCalibrationSession.
CalibrationSession ReadCalibrationInput(const std::string& path);

}  // namespace castbench::datasets
