// The calibration chain: named transforms from a pixel to the robot base and to the tool.
//
// The paper (section 3.2, Figure 13) writes, in row-vector form,
//   C_v M_c = C_c      pixel -> camera        (M_c: the intrinsics, Zhang's method)
//   C_c M_u = C_u      camera -> robot        (M_u: the eye-in-hand hand-eye transform)
//   C_u M_t = C_e      robot -> tool centre   (M_t: the probe's tool transform, a translation)
//   => C_e = M_c M_u M_t C_v.
// Written out with column vectors and the names used here (T_to_from maps `from` coordinates
// to `to` coordinates):
//   M_c : pixel (u, v) -> undistorted normalised (x, y) -> the ray d_c = (x, y, 1) in the
//         camera frame (a pixel fixes a ray; its depth comes from the scanner's point cloud);
//   M_u : T_base_camera = T_base_flange * T_flange_camera (T_base_flange: the robot's reported
//         flange pose, forward kinematics; T_flange_camera: the hand-eye result), so a camera
//         point X_c is X_base = T_base_camera X_c and the ray is (o, d) = (t_base_camera,
//         R_base_camera d_c);
//   M_t : the tool point, tool_base = T_base_flange * t_flange_tcp (pivot calibration), and
//         the flange pose that brings the tool tip to a base point P with orientation R:
//         T_base_flange = [R, P - R t_flange_tcp].
#pragma once

#include "algorithms/calibration/camera_model.h"
#include "algorithms/core/types.h"

namespace castbench::calibration {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();  // unit
  Vec3 At(double s) const { return origin + s * direction; }
};

// T_base_camera = T_base_flange * T_flange_camera.
Isometry3 BaseFromCamera(const Isometry3& T_base_flange, const Isometry3& T_flange_camera);

// The tool tip in base coordinates: T_base_flange * t_flange_tcp.
Vec3 ToolPoint(const Isometry3& T_base_flange, const Vec3& t_flange_tcp);

// The flange pose that puts the tool tip at `tool_base` with flange orientation R_base_flange.
Isometry3 FlangeForToolPoint(const Vec3& tool_base, const Eigen::Matrix3d& R_base_flange,
                             const Vec3& t_flange_tcp);

// Pixel -> ray in camera coordinates (origin 0), distortion undone iteratively
// (UndistortToNormalised). False if the pixel cannot be undistorted.
bool PixelToCameraRay(const Intrinsics& intrinsics, const Vec2& pixel, Ray* ray);

// Pixel -> ray in base coordinates through T_base_camera = T_base_flange * T_flange_camera.
bool PixelToBaseRay(const Intrinsics& intrinsics, const Isometry3& T_base_flange,
                    const Isometry3& T_flange_camera, const Vec2& pixel, Ray* ray);

// A base point -> pixel through the same chain (the inverse of PixelToBaseRay for points in
// front of the camera). False if the point is not in front of the camera.
bool BaseToPixel(const Intrinsics& intrinsics, const Isometry3& T_base_flange,
                 const Isometry3& T_flange_camera, const Vec3& X_base, Vec2* pixel);

// The point of `ray` closest to X (for checking a ray against a known point).
double RayPointDistance(const Ray& ray, const Vec3& X);

}  // namespace castbench::calibration
