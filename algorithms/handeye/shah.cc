#include <Eigen/SVD>

#include "algorithms/handeye/kronecker.h"
#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

bool Shah::SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C,
                      Isometry3* X, Isometry3* Z, bool* has_z, std::string* why) const {
  // A_i = F_i, B_i = C_i^-1: R_A R_X R_B^T = R_Z, vec(R_A R_X R_B^T) = (R_B (x) R_A) vec R_X.
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  for (std::size_t i = 0; i < F.size(); ++i) {
    const Eigen::Matrix3d Ra = F[i].linear(), Rb = C[i].linear().transpose();
    K += Kron<3, 3, 3, 3>(Rb, Ra);
  }
  Eigen::JacobiSVD<Eigen::Matrix<double, 9, 9>> svd(K, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d Rx, Rz;
  if (!RotationFromVec(svd.matrixV().col(0), &Rx) || !RotationFromVec(svd.matrixU().col(0), &Rz)) {
    *why = "shah: the singular vectors are not rotations";
    return false;
  }
  // [R_A, -I] [t_X; t_Z] = R_Z t_B - t_A.
  Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> Atb = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t i = 0; i < F.size(); ++i) {
    const Isometry3 B = C[i].inverse(Eigen::Isometry);
    Eigen::Matrix<double, 3, 6> M;
    M << F[i].linear(), -Eigen::Matrix3d::Identity();
    const Vec3 d = Rz * B.translation() - F[i].translation();
    AtA += M.transpose() * M;
    Atb += M.transpose() * d;
  }
  const Eigen::Matrix<double, 6, 1> t = AtA.ldlt().solve(Atb);
  X->linear() = Rx;
  X->translation() = t.head<3>();
  Z->linear() = Rz;
  Z->translation() = t.tail<3>();
  *has_z = true;
  if (!t.allFinite()) {
    *why = "shah: the translation system is singular";
    return false;
  }
  return true;
}

}  // namespace castbench::handeye
