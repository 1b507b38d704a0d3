#include "algorithms/cylinder/paper_gauss_newton.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "algorithms/core/timer.h"
#include "algorithms/cylinder/least_squares.h"

namespace castbench::cylinder {

Result PaperGaussNewton::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Normals3 estimated;
  N = &NormalsOrEstimate(P, N, options, &estimated);
  // (1) Plane through the normals-as-points: smallest principal component.
  Vec3 mean = Vec3::Zero();
  int count = 0;
  for (const auto& v : *N)
    if (v.squaredNorm() > 0) {
      mean += v.normalized();
      ++count;
    }
  if (count < 3) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "fewer than 3 usable normals";
    return r;
  }
  mean /= count;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& v : *N)
    if (v.squaredNorm() > 0) {
      const Vec3 u = v.normalized() - mean;
      C += u * u.transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  if (!(es.eigenvalues()(1) > 1e-12 * std::max(es.eigenvalues()(2), 1e-300))) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "the normals do not span a plane (a plane or a line of points)";
    return r;
  }
  Cylinder c;
  if (!CircleAlongAxis(P, es.eigenvectors().col(0), &c)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "no circle in the plane perpendicular to the initial axis";
    return r;
  }
  // (2) Linearised least squares of formulas 5-8 in centred coordinates.
  const Vec3 cu = Centroid(P);
  Vec3 p1 = c.point - cu, a = c.axis.normalized();
  p1 -= a * a.dot(p1);
  double rad = c.radius;
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  using Mat7 = Eigen::Matrix<double, 7, 7>;
  r.summary.termination = Termination::kMaxIterations;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    Mat7 AtA = Mat7::Zero();
    Vec7 AtY = Vec7::Zero();
    for (const auto& x : P) {
      const Vec3 w = x - cu - p1;
      const double s = a.dot(w);
      const double f0 = (w.squaredNorm() - s * s - rad * rad) / (2 * rad);
      Vec7 row;
      row.head<3>() = (-w + s * a) / rad;  // df/d(x1, y1, z1)
      // df/d(a, b, c), restricted to changes that keep (a, b, c) a unit vector: f is a distance
      // only for |(a, b, c)| = 1, and a free scale would let the solution shrink the axis.
      const Vec3 g = -s * w / rad;
      row.segment<3>(3) = g - a * a.dot(g);
      row(6) = -1 - f0 / rad;  // df/dr
      AtA.selfadjointView<Eigen::Lower>().rankUpdate(row);
      AtY -= row * f0;
    }
    AtA = AtA.selfadjointView<Eigen::Lower>();
    Eigen::SelfAdjointEigenSolver<Mat7> eig(AtA);
    const double top = eig.eigenvalues().maxCoeff();
    Vec7 X = Vec7::Zero();
    for (int k = 0; k < 7; ++k) {
      const double l = eig.eigenvalues()(k);
      if (l > 1e-12 * top) {
        const Vec7 v = eig.eigenvectors().col(k);
        X += v * (v.dot(AtY) / l);
      }
    }
    if (!X.allFinite()) {
      r.summary.termination = Termination::kFailed;
      r.summary.message = "non-finite update";
      return r;
    }
    p1 += X.head<3>();
    a = (a + X.segment<3>(3)).normalized();
    rad += X(6);
    p1 -= a * a.dot(p1);
    if (!(rad > 0) || !p1.allFinite() || !a.allFinite()) {
      r.summary.termination = Termination::kFailed;
      r.summary.message = "the iteration diverged";
      return r;
    }
    const double step =
        X.head<3>().norm() / (1 + rad) + X.segment<3>(3).norm() + std::fabs(X(6)) / (1 + rad);
    if (step <= options.tolerance) {
      r.summary.termination = Termination::kConverged;
      ++it;
      break;
    }
  }
  r.summary.iterations = it;
  r.cylinder = Cylinder{p1 + cu, a, rad};
  Finish(P, P, options, &r);
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::cylinder
