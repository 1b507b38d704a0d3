#include "algorithms/calibration/chain.h"

#include "algorithms/calibration/camera_calibration.h"

namespace castbench::calibration {

Isometry3 BaseFromCamera(const Isometry3& T_base_flange, const Isometry3& T_flange_camera) {
  return T_base_flange * T_flange_camera;
}

Vec3 ToolPoint(const Isometry3& T_base_flange, const Vec3& t_flange_tcp) {
  return T_base_flange * t_flange_tcp;
}

Isometry3 FlangeForToolPoint(const Vec3& tool_base, const Eigen::Matrix3d& R_base_flange,
                             const Vec3& t_flange_tcp) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = R_base_flange;
  T.translation() = tool_base - R_base_flange * t_flange_tcp;
  return T;
}

bool PixelToCameraRay(const Intrinsics& intrinsics, const Vec2& pixel, Ray* ray) {
  Vec2 xy;
  if (!UndistortToNormalised(intrinsics, pixel, &xy)) return false;
  ray->origin = Vec3::Zero();
  ray->direction = Vec3(xy.x(), xy.y(), 1).normalized();
  return true;
}

bool PixelToBaseRay(const Intrinsics& intrinsics, const Isometry3& T_base_flange,
                    const Isometry3& T_flange_camera, const Vec2& pixel, Ray* ray) {
  Ray c;
  if (!PixelToCameraRay(intrinsics, pixel, &c)) return false;
  const Isometry3 T = BaseFromCamera(T_base_flange, T_flange_camera);
  ray->origin = T.translation();
  ray->direction = T.linear() * c.direction;
  return true;
}

bool BaseToPixel(const Intrinsics& intrinsics, const Isometry3& T_base_flange,
                 const Isometry3& T_flange_camera, const Vec3& X_base, Vec2* pixel) {
  const Vec3 Xc = BaseFromCamera(T_base_flange, T_flange_camera).inverse() * X_base;
  if (!(Xc.z() > 0)) return false;
  *pixel = Project(intrinsics, Xc);
  return pixel->allFinite();
}

double RayPointDistance(const Ray& ray, const Vec3& X) {
  const Vec3 d = X - ray.origin;
  return (d - d.dot(ray.direction) * ray.direction).norm();
}

}  // namespace castbench::calibration
