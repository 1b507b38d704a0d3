// Eye-in-hand camera poses for a six-axis robot (the paper's KUKA KR20 with the RVC camera on
// its flange, "Eye-in-Hand" as in Tsai & Lenz 1989): T_base_camera = T_base_flange *
// T_flange_camera. Camera frames follow OpenCV: z along the optical axis, x right, y down.
#pragma once

#include "algorithms/core/types.h"

namespace castbench::generators {

// The camera at `eye` looking at `target`; `down` is a hint for the image's y axis.
Isometry3 LookAt(const Vec3& eye, const Vec3& target, const Vec3& down);

// The fixed hand-eye transform of the synthetic rig: the camera 98 mm ahead of the flange
// and 71 mm off its axis, turned a little, as a bracket would hold it.
Isometry3 DefaultHandEye();

struct RobotView {
  Isometry3 T_base_flange = Isometry3::Identity();
  Isometry3 T_base_camera = Isometry3::Identity();
};

// The flange pose that puts the camera at T_base_camera.
RobotView ViewFromCamera(const Isometry3& T_base_camera, const Isometry3& T_flange_camera);

}  // namespace castbench::generators
