// Synthetic eye-in-hand sessions with known truth for the hand-eye tests: a planar grid in the
// base frame, the camera looking at it from random tilted poses, exact or noisy corners.
#pragma once

#include <cmath>
#include <numbers>

#include "algorithms/calibration/camera_model.h"
#include "algorithms/core/rng.h"
#include "algorithms/handeye/handeye.h"

namespace castbench::testing {

struct HandEyeSample {
  handeye::Input input;  // views with T_base_flange, image and T_camera_target
  Isometry3 X = Isometry3::Identity(), Z = Isometry3::Identity();
  calibration::Intrinsics K;
};

inline Eigen::Matrix3d RandomRotation(Rng& rng, double max_deg) {
  Vec3 axis(rng.Normal(), rng.Normal(), rng.Normal());
  axis.normalize();
  const double a = rng.Uniform(0, max_deg) * std::numbers::pi / 180;
  return Eigen::AngleAxisd(a, axis).toRotationMatrix();
}

// n views of a cols x rows grid (spacing mm) from 350-600 mm, tilted up to tilt_deg about the
// grid's centre. Pixel noise sigma_px on the corners; flange poses reported with isotropic
// repeatability noise (sigma_mm per axis, sigma_deg per axis in the flange frame).
inline HandEyeSample SampleHandEye(int n, std::uint64_t seed, double sigma_px = 0,
                                   double sigma_mm = 0, double sigma_deg = 0, double tilt_deg = 35,
                                   int cols = 11, int rows = 8, double spacing = 20) {
  Rng rng(seed);
  HandEyeSample s;
  s.K.model = calibration::DistortionModel::kBrown;
  s.K.p = {1250 + rng.Uniform(-50, 50),
           1248 + rng.Uniform(-50, 50),
           0,
           640 + rng.Uniform(-8, 8),
           512 + rng.Uniform(-8, 8),
           -0.12,
           0.08,
           0.0008,
           -0.0005,
           0};
  s.X.linear() = RandomRotation(rng, 180);
  s.X.translation() = Vec3(rng.Uniform(-80, 80), rng.Uniform(-80, 80), rng.Uniform(20, 150));
  s.Z.linear() = RandomRotation(rng, 180);
  s.Z.translation() = Vec3(rng.Uniform(300, 700), rng.Uniform(-300, 300), rng.Uniform(-100, 100));
  s.input.width = 1280;
  s.input.height = 1024;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) s.input.model.emplace_back(c * spacing, r * spacing, 0);
  }
  const Vec3 centre((cols - 1) * spacing / 2, (rows - 1) * spacing / 2, 0);
  for (int i = 0; i < n; ++i) {
    // Camera in the target frame: on a tilted direction above the grid, looking at its centre,
    // rolled at random.
    const Eigen::Matrix3d tilt = RandomRotation(rng, tilt_deg);
    const double dist = rng.Uniform(350, 600);
    const Vec3 eye = centre + tilt * Vec3(0, 0, -dist);  // target z points away from camera
    Vec3 zc = (centre - eye).normalized();
    Vec3 up(rng.Normal(), rng.Normal(), rng.Normal());
    Vec3 xc = up.cross(zc).normalized();
    Vec3 yc = zc.cross(xc);
    Isometry3 T_target_camera = Isometry3::Identity();
    T_target_camera.linear().col(0) = xc;
    T_target_camera.linear().col(1) = yc;
    T_target_camera.linear().col(2) = zc;
    T_target_camera.translation() = eye + Vec3(rng.Uniform(-20, 20), rng.Uniform(-20, 20), 0);
    const Isometry3 T_ct = T_target_camera.inverse(Eigen::Isometry);
    handeye::View v;
    const Isometry3 F_true = s.Z * T_target_camera * s.X.inverse(Eigen::Isometry);
    v.T_base_flange = F_true;
    if (sigma_mm > 0 || sigma_deg > 0) {
      const Vec3 w(rng.Normal(0, sigma_deg), rng.Normal(0, sigma_deg), rng.Normal(0, sigma_deg));
      const double a = w.norm() * std::numbers::pi / 180;
      if (a > 0) v.T_base_flange.linear() = F_true.linear() * Eigen::AngleAxisd(a, w.normalized());
      v.T_base_flange.translation() +=
          Vec3(rng.Normal(0, sigma_mm), rng.Normal(0, sigma_mm), rng.Normal(0, sigma_mm));
    }
    v.T_camera_target = T_ct;
    for (const Vec3& P : s.input.model) {
      Vec2 uv = calibration::Project(s.K, T_ct * P);
      if (sigma_px > 0) uv += Vec2(rng.Normal(0, sigma_px), rng.Normal(0, sigma_px));
      v.image.push_back(uv);
    }
    s.input.views.push_back(v);
  }
  return s;
}

// The same session reduced to pose pairs (no image points).
inline handeye::Input PosePairsOnly(handeye::Input in) {
  for (auto& v : in.views) v.image.clear();
  return in;
}

}  // namespace castbench::testing
