// Small linear-algebra helpers of the Kronecker-product methods (andreff, shah, li).
#pragma once

#include <Eigen/Core>

namespace castbench::handeye {

// A (x) B for fixed-size matrices.
template <int RA, int CA, int RB, int CB>
Eigen::Matrix<double, RA * RB, CA * CB> Kron(const Eigen::Matrix<double, RA, CA>& A,
                                             const Eigen::Matrix<double, RB, CB>& B) {
  Eigen::Matrix<double, RA * RB, CA * CB> K;
  for (int i = 0; i < RA; ++i) {
    for (int j = 0; j < CA; ++j) K.template block<RB, CB>(i * RB, j * CB) = A(i, j) * B;
  }
  return K;
}

// The 3x3 matrix of a column-major vec, scaled to determinant +1 (sign and cube root), then the
// nearest rotation. False if the determinant is (nearly) zero.
bool RotationFromVec(const Eigen::Matrix<double, 9, 1>& v, Eigen::Matrix3d* R);

}  // namespace castbench::handeye
