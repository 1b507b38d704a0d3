// The pinhole camera with lens distortion shared by every calibration method (intrinsics,
// hand-eye ML, the generator's calibration sessions). One parameter block of 10 doubles,
// templated so Ceres can differentiate it:
//   [fx, fy, skew, cx, cy, k1, k2, p1, p2, k3]
// Model `zhang` (Zhang, MSR-TR-98-71): fx = alpha, fy = beta, skew = gamma, radial k1 k2 on the
// normalised coordinates; p1 = p2 = k3 = 0. Model `brown` (OpenCV's order k1 k2 p1 p2 k3):
// skew = 0, radial k1 k2 k3 and tangential p1 p2.
//   x = X/Z, y = Y/Z, r2 = x^2 + y^2, radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
//   xd = x radial + 2 p1 x y + p2 (r2 + 2 x^2),  yd = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
//   u = fx xd + skew yd + cx,  v = fy yd + cy
// Zhang's report applies the distortion to the normalised coordinates exactly as above
// (his eq. 11 written with u0, v0 is the same map when skew is small; we use the normalised
// form for both models).
#pragma once

#include <array>
#include <string>

#include "algorithms/core/types.h"

namespace castbench::calibration {

enum class DistortionModel { kZhang, kBrown };

inline constexpr int kIntrinsicsSize = 10;
enum IntrinsicsIndex { kFx = 0, kFy, kSkew, kCx, kCy, kK1, kK2, kP1, kP2, kK3 };

struct Intrinsics {
  DistortionModel model = DistortionModel::kBrown;
  std::array<double, kIntrinsicsSize> p{};  // see the layout above
  double fx() const { return p[kFx]; }
  double fy() const { return p[kFy]; }
  double skew() const { return p[kSkew]; }
  double cx() const { return p[kCx]; }
  double cy() const { return p[kCy]; }
  Eigen::Matrix3d K() const {
    Eigen::Matrix3d k;
    k << p[kFx], p[kSkew], p[kCx], 0, p[kFy], p[kCy], 0, 0, 1;
    return k;
  }
};

// Normalised (x, y) -> distorted normalised (xd, yd).
template <typename T>
void Distort(const T* intr, const T& x, const T& y, T* xd, T* yd) {
  const T r2 = x * x + y * y;
  const T radial = T(1) + intr[kK1] * r2 + intr[kK2] * r2 * r2 + intr[kK3] * r2 * r2 * r2;
  *xd = x * radial + T(2) * intr[kP1] * x * y + intr[kP2] * (r2 + T(2) * x * x);
  *yd = y * radial + intr[kP1] * (r2 + T(2) * y * y) + T(2) * intr[kP2] * x * y;
}

// A point in camera coordinates (Z > 0) -> pixel (u, v).
template <typename T>
void Project(const T* intr, const T* Xc, T* uv) {
  const T x = Xc[0] / Xc[2];
  const T y = Xc[1] / Xc[2];
  T xd, yd;
  Distort(intr, x, y, &xd, &yd);
  uv[0] = intr[kFx] * xd + intr[kSkew] * yd + intr[kCx];
  uv[1] = intr[kFy] * yd + intr[kCy];
}

inline Vec2 Project(const Intrinsics& in, const Vec3& Xc) {
  double uv[2];
  Project(in.p.data(), Xc.data(), uv);
  return Vec2(uv[0], uv[1]);
}

}  // namespace castbench::calibration
