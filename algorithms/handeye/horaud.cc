#include <Eigen/Eigenvalues>

#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

namespace {
using Mat4 = Eigen::Matrix4d;
// q = (w, x, y, z); L(q) p = q p, R(q) p = p q.
Mat4 Left(const Eigen::Quaterniond& q) {
  Mat4 L;
  L << q.w(), -q.x(), -q.y(), -q.z(),  //
      q.x(), q.w(), -q.z(), q.y(),     //
      q.y(), q.z(), q.w(), -q.x(),     //
      q.z(), -q.y(), q.x(), q.w();
  return L;
}
Mat4 Right(const Eigen::Quaterniond& q) {
  Mat4 R;
  R << q.w(), -q.x(), -q.y(), -q.z(),  //
      q.x(), q.w(), q.z(), -q.y(),     //
      q.y(), -q.z(), q.w(), q.x(),     //
      q.z(), q.y(), -q.x(), q.w();
  return R;
}
Eigen::Quaterniond Positive(Eigen::Quaterniond q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}
}  // namespace

bool Horaud::SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C,
                        Isometry3* X, Isometry3*, bool*, std::string* why) const {
  const std::vector<Motion> motions = Motions(F, C);
  Mat4 S = Mat4::Zero();
  for (const Motion& m : motions) {
    const Eigen::Quaterniond qa = Positive(Eigen::Quaterniond(m.A.linear()));
    const Eigen::Quaterniond qb = Positive(Eigen::Quaterniond(m.B.linear()));
    const Mat4 D = Left(qa) - Right(qb);
    S += D.transpose() * D;
  }
  Eigen::SelfAdjointEigenSolver<Mat4> es(S);
  if (es.info() != Eigen::Success || !(es.eigenvalues()(1) > 1e-14 * es.eigenvalues()(3))) {
    *why = "horaud: the quaternion system has a null space of dimension > 1";
    return false;
  }
  const Eigen::Vector4d v = es.eigenvectors().col(0);
  const Eigen::Quaterniond q(v(0), v(1), v(2), v(3));
  const Eigen::Matrix3d R = NearestRotation(q.normalized().toRotationMatrix());
  X->linear() = R;
  X->translation() = SolveTranslationAXXB(motions, R);
  return true;
}

}  // namespace castbench::handeye
