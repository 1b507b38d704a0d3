#include "algorithms/circle/algebraic.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>

namespace castbench::circle {

Eigen::Vector3d MeanXYZ(const Points2& pts) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& p : pts) m += Eigen::Vector3d(p.x(), p.y(), p.squaredNorm());
  return m / static_cast<double>(pts.size());
}

Eigen::Vector4d AlgebraicFitSvd(const Points2& pts, const Eigen::Matrix4d& n_matrix) {
  const Eigen::Index n = static_cast<Eigen::Index>(pts.size());
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(n, 4), 4);  // zero rows
  // leave ZᵀZ unchanged and give the thin SVD all four right singular vectors.
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2& p = pts[static_cast<std::size_t>(i)];
    z.row(i) << p.squaredNorm(), p.x(), p.y(), 1.0;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(z, Eigen::ComputeThinV);
  const Eigen::Vector4d s = svd.singularValues();
  const Eigen::Matrix4d v = svd.matrixV();
  if (s[3] < 1e-12 * s[0]) return v.col(3);  // the points lie on a circle (or line) exactly
  // With W = V S Vᵀ (so ZᵀZ = W²) the problem W² a = η N a becomes the symmetric eigenproblem
  // (W N⁻¹ W) a* = η a*, a = W⁻¹ a*; N's inertia carries over: one negative eigenvalue.
  const Eigen::Matrix4d w = v * s.asDiagonal() * v.transpose();
  Eigen::Matrix4d k = w * n_matrix.inverse() * w;
  k = (0.5 * (k + k.transpose())).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(k);
  const Eigen::Vector4d a_star = eig.eigenvectors().col(1);
  return v * s.cwiseInverse().asDiagonal() * v.transpose() * a_star;
}

}  // namespace castbench::circle
