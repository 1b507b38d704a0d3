#include <Eigen/Eigenvalues>

#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

bool Park::SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C,
                      Isometry3* X, Isometry3*, bool*, std::string* why) const {
  const std::vector<Motion> motions = Motions(F, C);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const Motion& m : motions) {
    const Eigen::AngleAxisd a(m.A.linear()), b(m.B.linear());
    M += (b.angle() * b.axis()) * (a.angle() * a.axis()).transpose();
  }
  // R_X = (M^T M)^(-1/2) M^T.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M.transpose() * M);
  const Vec3 ev = es.eigenvalues();
  if (!(ev(0) > 1e-12 * ev(2))) {
    *why = "park: M^T M is singular (rotation axes do not span 3-space)";
    return false;
  }
  const Eigen::Matrix3d inv_sqrt = es.eigenvectors() * ev.cwiseSqrt().cwiseInverse().asDiagonal() *
                                   es.eigenvectors().transpose();
  const Eigen::Matrix3d R = NearestRotation(inv_sqrt * M.transpose());
  X->linear() = R;
  X->translation() = SolveTranslationAXXB(motions, R);
  return true;
}

}  // namespace castbench::handeye
