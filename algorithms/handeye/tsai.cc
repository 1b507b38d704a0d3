#include <Eigen/Cholesky>
#include <cmath>

#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

namespace {
Eigen::Matrix3d Skew(const Vec3& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}
// Modified Rodrigues vector 2 sin(theta/2) n.
Vec3 Rodrigues2(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return 2.0 * std::sin(aa.angle() / 2) * aa.axis();
}
}  // namespace

bool Tsai::SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C,
                      Isometry3* X, Isometry3*, bool*, std::string* why) const {
  const std::vector<Motion> motions = Motions(F, C);
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Vec3 Atb = Vec3::Zero();
  for (const Motion& m : motions) {
    const Vec3 pa = Rodrigues2(m.A.linear()), pb = Rodrigues2(m.B.linear());
    const Eigen::Matrix3d S = Skew(pa + pb);
    AtA += S.transpose() * S;
    Atb += S.transpose() * (pb - pa);
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(AtA);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-14)) {
    *why = "tsai: the rotation system is singular";
    return false;
  }
  const Vec3 pp = ldlt.solve(Atb);
  const Vec3 p = 2.0 * pp / std::sqrt(1.0 + pp.squaredNorm());
  const double n2 = p.squaredNorm();
  Eigen::Matrix3d R = (1.0 - n2 / 2) * Eigen::Matrix3d::Identity() +
                      0.5 * (p * p.transpose() + std::sqrt(std::max(0.0, 4.0 - n2)) * Skew(p));
  R = NearestRotation(R);
  X->linear() = R;
  X->translation() = SolveTranslationAXXB(motions, R);
  return true;
}

}  // namespace castbench::handeye
