#include <Eigen/Cholesky>

#include "algorithms/handeye/kronecker.h"
#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

bool Li::SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C, Isometry3* X,
                    Isometry3* Z, bool* has_z, std::string* why) const {
  using Mat24 = Eigen::Matrix<double, 24, 24>;
  using Vec24 = Eigen::Matrix<double, 24, 1>;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Mat24 AtA = Mat24::Zero();
  Vec24 Atb = Vec24::Zero();
  for (std::size_t i = 0; i < F.size(); ++i) {
    const Isometry3 B = C[i].inverse(Eigen::Isometry);
    const Eigen::Matrix3d Ra = F[i].linear(), Rb = B.linear();
    Eigen::Matrix<double, 12, 24> K = Eigen::Matrix<double, 12, 24>::Zero();
    K.block<9, 9>(0, 0) = Kron<3, 3, 3, 3>(I, Ra);
    K.block<9, 9>(0, 9) = -Kron<3, 3, 3, 3>(Rb.transpose(), I);
    K.block<3, 9>(9, 9) =
        -Kron<1, 3, 3, 3>(Eigen::Matrix<double, 1, 3>(B.translation().transpose()), I);
    K.block<3, 3>(9, 18) = Ra;
    K.block<3, 3>(9, 21) = -I;
    Eigen::Matrix<double, 12, 1> b = Eigen::Matrix<double, 12, 1>::Zero();
    b.tail<3>() = -F[i].translation();
    AtA += K.transpose() * K;
    Atb += K.transpose() * b;
  }
  Eigen::LDLT<Mat24> ldlt(AtA);
  const Vec24 x = ldlt.solve(Atb);
  Eigen::Matrix3d Rx, Rz;
  if (ldlt.info() != Eigen::Success || !x.allFinite() || !RotationFromVec(x.segment<9>(0), &Rx) ||
      !RotationFromVec(x.segment<9>(9), &Rz)) {
    *why = "li: the Kronecker system is singular";
    return false;
  }
  X->linear() = Rx;
  // The translations of the same solve (Li's linear solution; only the rotations are
  // projected onto SO(3)).
  X->translation() = x.segment<3>(18);
  Z->linear() = Rz;
  Z->translation() = x.segment<3>(21);
  *has_z = true;
  return true;
}

}  // namespace castbench::handeye
