#include "generators/robot_poses.h"

#include <cmath>

namespace castbench::generators {

Isometry3 LookAt(const Vec3& eye, const Vec3& target, const Vec3& down) {
  const Vec3 z = (target - eye).normalized();
  Vec3 y = down - down.dot(z) * z;
  if (y.norm() < 1e-9) y = z.unitOrthogonal();
  y.normalize();
  const Vec3 x = y.cross(z);
  Isometry3 T = Isometry3::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

Isometry3 DefaultHandEye() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  Isometry3 T = Isometry3::Identity();
  T.linear() =
      (Eigen::AngleAxisd(90.0 * kDeg, Vec3::UnitZ()) *
       Eigen::AngleAxisd(-1.2 * kDeg, Vec3::UnitY()) * Eigen::AngleAxisd(0.8 * kDeg, Vec3::UnitX()))
          .toRotationMatrix();
  T.translation() = Vec3(32.5, -71.0, 98.4);
  return T;
}

RobotView ViewFromCamera(const Isometry3& T_base_camera, const Isometry3& T_flange_camera) {
  RobotView v;
  v.T_base_camera = T_base_camera;
  v.T_base_flange = T_base_camera * T_flange_camera.inverse();
  return v;
}

}  // namespace castbench::generators
