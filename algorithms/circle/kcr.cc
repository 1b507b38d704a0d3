#include "algorithms/circle/kcr.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace castbench::circle {

KcrBound CircleKcr(const Points2& points, const Circle2& truth, double sigma) {
  KcrBound k;
  if (!(sigma >= 0) || !std::isfinite(sigma) || !truth.center.allFinite() || !(truth.radius > 0) ||
      !AllFinite(points)) {
    k.message = "sigma, the circle and the points must be finite, sigma >= 0 and radius > 0";
    return k;
  }
  if (points.size() < 3) {
    k.message = "the bound needs at least 3 points";
    return k;
  }
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Vec2 d = p - truth.center;
    const double len = d.norm();
    if (!(len > 0)) {
      k.message = "a point sits at the circle's centre";
      return k;
    }
    const Eigen::Vector3d row(-d.x() / len, -d.y() / len, -1.0);
    jtj.noalias() += row * row.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(jtj);
  const Eigen::Vector3d lambda = eig.eigenvalues();
  if (!(lambda[0] > 1e-12 * lambda[2])) {
    k.message = "the points' directions from the centre do not determine the circle";
    return k;
  }
  const Eigen::Matrix3d inv =
      eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  k.covariance = sigma * sigma * inv;
  k.center_mse = k.covariance(0, 0) + k.covariance(1, 1);
  k.radius_variance = k.covariance(2, 2);
  k.valid = true;
  return k;
}

}  // namespace castbench::circle
