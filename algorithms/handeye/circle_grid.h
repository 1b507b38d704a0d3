// A circle grid's image points: each is the centre of its circle's imaged ellipse, which lies
// off the projected circle centre by the perspective. The centre is the pole of the line at
// infinity under the image's dual conic H C* H^T, with C* = diag(rho^2, rho^2, -1) the dual
// conic of a circle of radius rho about its centre and H = [r1 r2 t] the homography from the
// target plane there to the camera. Up to scale it is x_c = t_z t - rho^2 (r1_z r1 + r2_z r2):
// a ray in camera coordinates, distorted and projected like a point.
#pragma once

#include <Eigen/Core>

namespace castbench::handeye {

// t: the circle's centre in camera coordinates; r1, r2: the target's x and y axes there.
template <typename T>
Eigen::Matrix<T, 3, 1> EllipseCentreRay(const Eigen::Matrix<T, 3, 1>& t,
                                        const Eigen::Matrix<T, 3, 1>& r1,
                                        const Eigen::Matrix<T, 3, 1>& r2, const T& rho) {
  return t * t(2) - rho * rho * (r1 * r1(2) + r2 * r2(2));
}

}  // namespace castbench::handeye
