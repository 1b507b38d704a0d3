// Readers of the public hand-eye reference data in shared/data/handeye (see its README for
// the sources, conventions and units), converted to castbench's eye-in-hand convention
// (algorithms/handeye/handeye.h): T_base_flange_i X T_camera_target_i = Z, millimetres.
// - Tabb & Ahmad Yousef DS1 (tabb_ds1/): A_i X_t = Z_t B_i with A_i = [R|t] of cali.txt
//   (world2cam = T_camera_target), B_i of robot_cali.txt (base2gripper, T_base_flange^-1),
//   X_t = T_target_base and Z_t = T_camera_flange (rwhe_AA_RPI/transformations.txt). So
//   T_base_flange_i = B_i^-1, T_camera_target_i = A_i, X = Z_t^-1, Z = X_t^-1. Units mm.
// - camodocal (camodocal/): eye-to-hand pairs T1_i (tip in base) and T2_i (tag in camera),
//   A = T1_0^-1 T1_i, B = T2_0^-1 T2_i, A X = X B, X = the tag in the tip. In our form:
//   T_base_flange_i = T1_i, T_camera_target_i = T2_i^-1, and X is ArmTipToMarkerTagTransform;
//   no Z reference (Z = T_base_camera is not stored). Metres in the files, mm here.
// Readers throw datasets::FormatError naming the file, the line and the problem.
#pragma once

#include <string>
#include <vector>

#include "algorithms/core/types.h"

namespace castbench::datasets {

struct HandEyeReference {
  std::string name;
  std::vector<Isometry3> T_base_flange;           // one per view, mm
  std::vector<Isometry3> T_camera_target;         // one per view, mm
  Isometry3 X_reference = Isometry3::Identity();  // T_flange_camera (our X)
  bool has_z = false;
  Isometry3 Z_reference = Isometry3::Identity();  // T_base_target (our Z)
  // Tabb: the camera matrix and distortion of cali.txt (the same on every line).
  std::vector<double> K, distortion;
};

HandEyeReference ReadTabb(const std::string& dir);
HandEyeReference ReadCamodocal(const std::string& dir);

}  // namespace castbench::datasets
