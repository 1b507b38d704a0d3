#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "algorithms/handeye/methods.h"

namespace castbench::handeye {

namespace {
Eigen::Matrix3d Skew(const Vec3& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}
// Unit dual quaternion (q, q') of a rigid motion, q' = 1/2 (0, t) q; the sign chosen so that
// the real part's scalar is >= 0 (the screw congruence needs A's and B's signs to agree).
void DualQuaternion(const Isometry3& T, Eigen::Quaterniond* q, Eigen::Quaterniond* qd) {
  *q = Eigen::Quaterniond(T.linear());
  if (q->w() < 0) q->coeffs() = -q->coeffs();
  const Vec3 t = T.translation();
  const Eigen::Quaterniond tq(0, t.x(), t.y(), t.z());
  *qd = tq * *q;
  qd->coeffs() *= 0.5;
}
}  // namespace

bool Daniilidis::SolvePairs(const std::vector<Isometry3>& F, const std::vector<Isometry3>& C,
                            Isometry3* X, Isometry3*, bool*, std::string* why) const {
  using Mat8 = Eigen::Matrix<double, 8, 8>;
  using Vec8 = Eigen::Matrix<double, 8, 1>;
  std::vector<Motion> motions = Motions(F, C);
  // Translations in units of their RMS length (see methods.h).
  double ss = 0;
  for (const Motion& m : motions) {
    ss += m.A.translation().squaredNorm() + m.B.translation().squaredNorm();
  }
  const double L = motions.empty() ? 1.0 : std::sqrt(ss / double(2 * motions.size()));
  const double scale = L > 0 ? L : 1.0;
  Mat8 S = Mat8::Zero();
  for (Motion m : motions) {
    m.A.translation() /= scale;
    m.B.translation() /= scale;
    Eigen::Quaterniond qa, qad, qb, qbd;
    DualQuaternion(m.A, &qa, &qad);
    DualQuaternion(m.B, &qb, &qbd);
    const Vec3 a = qa.vec(), ad = qad.vec(), b = qb.vec(), bd = qbd.vec();
    // Unknowns (q0, qv, q'0, q'v).
    Eigen::Matrix<double, 6, 8> M = Eigen::Matrix<double, 6, 8>::Zero();
    M.block<3, 1>(0, 0) = a - b;
    M.block<3, 3>(0, 1) = Skew(a + b);
    M.block<3, 1>(3, 0) = ad - bd;
    M.block<3, 3>(3, 1) = Skew(ad + bd);
    M.block<3, 1>(3, 4) = a - b;
    M.block<3, 3>(3, 5) = Skew(a + b);
    S += M.transpose() * M;
  }
  Eigen::SelfAdjointEigenSolver<Mat8> es(S);
  if (es.info() != Eigen::Success ||
      !(es.eigenvalues()(2) > 1e-12 * std::max(1.0, es.eigenvalues()(7)))) {
    *why = "daniilidis: the null space of the motion stack has dimension > 2";
    return false;
  }
  // The two null vectors (smallest eigenvalues), each split into real and dual parts.
  const Vec8 v1 = es.eigenvectors().col(0), v2 = es.eigenvectors().col(1);
  const Eigen::Vector4d u1 = v1.head<4>(), w1 = v1.tail<4>(), u2 = v2.head<4>(), w2 = v2.tail<4>();
  // x = l1 v1 + l2 v2 with q.q = 1 and q.q' = 0.
  const double a = u1.dot(w1), b = u1.dot(w2) + u2.dot(w1), c = u2.dot(w2);
  const double uu11 = u1.dot(u1), uu12 = u1.dot(u2), uu22 = u2.dot(u2);
  double l1 = 0, l2 = 0;
  // Solve in the ratio whose quadratic has the larger leading coefficient.
  const bool in_s = std::abs(a) >= std::abs(c);  // s = l1 / l2 (else r = l2 / l1)
  const double qa = in_s ? a : c, qc = in_s ? c : a;
  double roots[2];
  int nroots = 0;
  if (std::abs(qa) < 1e-300) {
    if (std::abs(b) < 1e-300) {
      *why = "daniilidis: the dual-quaternion constraint is degenerate";
      return false;
    }
    roots[nroots++] = -qc / b;
  } else {
    const double disc = std::max(0.0, b * b - 4 * qa * qc);
    const double sq = std::sqrt(disc);
    // Numerically stable roots.
    const double qq = -0.5 * (b + (b >= 0 ? sq : -sq));
    roots[nroots++] = qq / qa;
    if (std::abs(qq) > 1e-300) roots[nroots++] = qc / qq;
  }
  // Of the roots, the one whose unit dual quaternion fits the motions best: its residual
  // x^T S x = l1^2 e1 + l2^2 e2 (v1, v2 orthonormal eigenvectors). Daniilidis' rule, the
  // largest |l1 u1 + l2 u2|^2, breaks a tie (noise-free data: both residuals 0). The real
  // parts of the null space are parallel ((q, q') and (0, q) span it), so one root is
  // spurious: at infinity on exact data, and with noise a huge ratio whose |u|^2 comes from
  // the noise in the nearly vanishing real part; it can win Daniilidis' rule and gave X
  // 180 degrees off with a translation of 1e6 mm on sessions of 5 to 40 views.
  const double e1 = std::max(0.0, es.eigenvalues()(0)), e2 = std::max(0.0, es.eigenvalues()(1));
  double best = -1, best_cost = 0;
  for (int k = 0; k < nroots; ++k) {
    const double s = roots[k];
    // |l1 u1 + l2 u2|^2 with (l1, l2) = (s, 1) or (1, s).
    const double f = in_s ? s * s * uu11 + 2 * s * uu12 + uu22 : uu11 + 2 * s * uu12 + s * s * uu22;
    if (!(f > 0)) continue;
    const double l = 1.0 / std::sqrt(f);
    const double m1 = in_s ? s * l : l, m2 = in_s ? l : s * l;
    const double cost = m1 * m1 * e1 + m2 * m2 * e2;
    const double tie = 1e-12 * (e1 + e2 + 1e-300) * (m1 * m1 + m2 * m2 + 1);
    if (best < 0 || cost < best_cost - tie || (std::abs(cost - best_cost) <= tie && f > best)) {
      best = f;
      best_cost = cost;
      l1 = m1;
      l2 = m2;
    }
  }
  if (!(best > 0)) {
    *why = "daniilidis: no real combination of the null vectors is a unit dual quaternion";
    return false;
  }
  const Eigen::Vector4d qv = l1 * u1 + l2 * u2, qdv = l1 * w1 + l2 * w2;
  const Eigen::Quaterniond q(qv(0), qv(1), qv(2), qv(3)), qd(qdv(0), qdv(1), qdv(2), qdv(3));
  // t = 2 q' q*.
  const Eigen::Quaterniond tq = qd * q.conjugate();
  X->linear() = NearestRotation(q.normalized().toRotationMatrix());
  X->translation() = scale * 2.0 * tq.vec() / q.squaredNorm();
  if (!X->matrix().allFinite()) {
    *why = "daniilidis: non-finite solution";
    return false;
  }
  return true;
}

}  // namespace castbench::handeye
