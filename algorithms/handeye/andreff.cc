#include <Eigen/Cholesky>
#include <cmath>

#include "algorithms/handeye/kronecker.h"
#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

bool RotationFromVec(const Eigen::Matrix<double, 9, 1>& v, Eigen::Matrix3d* R) {
  const Eigen::Matrix3d M = Eigen::Map<const Eigen::Matrix3d>(v.data());
  const double d = M.determinant();
  if (!std::isfinite(d) || std::abs(d) < 1e-12 * std::pow(M.norm(), 3)) return false;
  const double s = (d > 0 ? 1.0 : -1.0) / std::cbrt(std::abs(d));
  *R = NearestRotation(s * M);
  return true;
}

bool Andreff::SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C,
                         Isometry3* X, Isometry3*, bool*, std::string* why) const {
  using Mat12 = Eigen::Matrix<double, 12, 12>;
  using Vec12 = Eigen::Matrix<double, 12, 1>;
  const std::vector<Motion> motions = Motions(F, C);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Mat12 AtA = Mat12::Zero();
  Vec12 Atb = Vec12::Zero();
  for (const Motion& m : motions) {
    const Eigen::Matrix3d Ra = m.A.linear(), Rb = m.B.linear();
    Eigen::Matrix<double, 12, 12> K = Eigen::Matrix<double, 12, 12>::Zero();
    K.block<9, 9>(0, 0) = Kron<3, 3, 3, 3>(I, Ra) - Kron<3, 3, 3, 3>(Rb.transpose(), I);
    const Eigen::Matrix<double, 1, 3> tb = m.B.translation().transpose();
    K.block<3, 9>(9, 0) = -Kron<1, 3, 3, 3>(tb, I);
    K.block<3, 3>(9, 9) = Ra - I;
    Vec12 b = Vec12::Zero();
    b.tail<3>() = -m.A.translation();
    AtA += K.transpose() * K;
    Atb += K.transpose() * b;
  }
  Eigen::LDLT<Mat12> ldlt(AtA);
  const Vec12 x = ldlt.solve(Atb);
  Eigen::Matrix3d R;
  if (ldlt.info() != Eigen::Success || !x.allFinite() || !RotationFromVec(x.head<9>(), &R)) {
    *why = "andreff: the Kronecker system is singular";
    return false;
  }
  X->linear() = R;
  X->translation() = x.tail<3>();  // the same solve's translation
  return true;
}

}  // namespace castbench::handeye
