// Eye-in-hand camera poses for a six-axis robot (the paper's KUKA KR20 with the RVC camera on
// its flange, "Eye-in-Hand" as in Tsai & Lenz 1989): T_base_camera = T_base_flange *
// T_flange_camera. Camera frames follow OpenCV: z along the optical axis, x right, y down.
#pragma once

#include <cstdint>
#include <memory>

#include "algorithms/core/rng.h"
#include "algorithms/core/types.h"

namespace castbench::generators {

// The camera at `eye` looking at `target`; `down` is a hint for the image's y axis.
Isometry3 LookAt(const Vec3& eye, const Vec3& target, const Vec3& down);

// The fixed hand-eye transform of the synthetic rig: the camera 98 mm ahead of the flange
// and 71 mm off its axis, turned a little, as a bracket would hold it.
Isometry3 DefaultHandEye();

struct RobotView {
  Isometry3 T_base_flange = Isometry3::Identity();  // true
  Isometry3 T_base_camera = Isometry3::Identity();  // true
  // What the robot reports (BuildScene draws it with the scene's robot_* parameters).
  Isometry3 T_base_flange_reported = Isometry3::Identity();
};

// The tool of the synthetic rig: an ultrasonic probe whose tip is 180 mm along the flange's
// z axis and 4 mm off it (t_flange_tcp, mm).
Vec3 DefaultTcp();

// The flange pose that puts the camera at T_base_camera.
RobotView ViewFromCamera(const Isometry3& T_base_camera, const Isometry3& T_flange_camera);

// The robot's pose error: what it reports for a flange pose it actually reached.
//  - Absolute accuracy: a smooth systematic function of the flange position (per axis RMS
//    accuracy_mm and accuracy_deg over random positions; four random sinusoids per component
//    with wavelength about 800 mm, so nearby poses err alike, as kinematic-model errors do).
//    One field per robot: it is drawn once from the model's seed.
//  - Repeatability: independent per pose (Gaussian, per-axis sigma repeatability_mm; rotation
//    vector per-axis sigma repeatability_deg), drawn from the caller's generator.
// Rotation errors are applied in the base frame: R_reported = exp(w) R_true,
// t_reported = t_true + e.
struct RobotAccuracy {
  double accuracy_mm = 0.3, accuracy_deg = 0.03;
  double repeatability_mm = 0.06, repeatability_deg = 0.005;
};

class RobotErrorModel {
 public:
  RobotErrorModel(const RobotAccuracy& accuracy, std::uint64_t seed);
  ~RobotErrorModel();
  RobotErrorModel(RobotErrorModel&&) noexcept;
  RobotErrorModel& operator=(RobotErrorModel&&) noexcept;

  const RobotAccuracy& accuracy() const { return accuracy_; }
  // The pose the robot reports when it is at T_true; draws six normals from `rng` (translation
  // first, then rotation).
  Isometry3 Reported(const Isometry3& T_true, Rng& rng) const;

  // The correlation of the accuracy field's errors at two flange positions `distance` mm
  // apart, over the model's random fields (random directions at one wavenumber k = 2 pi /
  // 800 mm): E[cos(k u . d)] = sin(k d) / (k d).
  static double FieldCorrelation(double distance);

 private:
  class Field;
  RobotAccuracy accuracy_;
  std::unique_ptr<Field> translation_, rotation_;
};

// exp of a rotation vector (radians).
Eigen::Matrix3d RotationExp(const Vec3& w);

}  // namespace castbench::generators
