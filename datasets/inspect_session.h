// The inspect verb's inputs (DESIGN.md, the command-line contract):
//  - poses.json: {"scans": [{"file": "scan_000.ply", "T_base_flange": [16]}, ...]}, the flange
//    pose the robot reported at each scan (4x4 row-major, mm);
//  - the calibration: {"T_flange_camera": [16], "t_flange_tcp": [3] (optional),
//    "covariance_T_flange_camera": [36] (optional; rotation rad then translation mm, a left
//    perturbation in the flange frame)}. The JSON that `calibrate hand-eye --json` prints is
//    one, with `calibrate tcp`'s t_flange_tcp added or not; other fields are ignored.
// Readers throw FormatError naming the file and the field.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/types.h"

namespace castbench::datasets {

struct InspectionPose {
  std::string file;  // as written (relative to the poses file's folder, or absolute)
  Isometry3 T_base_flange = Isometry3::Identity();
};

std::vector<InspectionPose> ReadInspectionPoses(const std::string& path);
void WriteInspectionPoses(const std::vector<InspectionPose>& poses, const std::string& path);

struct InspectionCalibration {
  Isometry3 T_flange_camera = Isometry3::Identity();
  std::optional<Vec3> t_flange_tcp;
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;
};

InspectionCalibration ReadInspectionCalibration(const std::string& path);
void WriteInspectionCalibration(const InspectionCalibration& c, const std::string& path);

}  // namespace castbench::datasets
