#include "algorithms/circle/fitter.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace castbench::circle {

bool Options::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "max_iterations must be positive";
    return false;
  }
  if (!(tolerance > 0) || !std::isfinite(tolerance)) {
    *why = "tolerance must be positive and finite";
    return false;
  }
  if (!(ransac_threshold > 0) || !std::isfinite(ransac_threshold)) {
    *why = "ransac_threshold must be a positive finite distance";
    return false;
  }
  if (ransac_max_trials < 1) {
    *why = "ransac_max_trials must be positive";
    return false;
  }
  if (!(ransac_confidence > 0 && ransac_confidence < 1)) {
    *why = "ransac_confidence must be in (0, 1)";
    return false;
  }
  return true;
}

Result Failure(Termination t, std::string message) {
  Result r;
  r.summary.termination = t;
  r.summary.message = std::move(message);
  return r;
}

bool CheckInput(const Points2& points, const Options& options, Normalized* out, Result* failed) {
  std::string why;
  if (!options.IsValid(&why)) {
    *failed = Failure(Termination::kInvalidInput, why);
    return false;
  }
  if (!AllFinite(points)) {
    *failed =
        Failure(Termination::kInvalidInput, "a point has a coordinate that is NaN or infinite");
    return false;
  }
  const std::size_t n = points.size();
  if (n < 3) {
    *failed = Failure(Termination::kDegenerate,
                      "a circle needs at least 3 points, got " + std::to_string(n));
    return false;
  }
  Vec2 c = Vec2::Zero();
  for (const auto& p : points) c += p;
  c /= static_cast<double>(n);
  Vec2 corr = Vec2::Zero();
  for (const auto& p : points) corr += p - c;
  c += corr / static_cast<double>(n);
  // Singular values of the centred points (relative accuracy, unlike the eigenvalues of
  // their scatter matrix): zero width across the best line means collinear points, and a
  // width within the rounding of coordinates as large as `extent` is collinear too.
  Eigen::MatrixXd centred(static_cast<Eigen::Index>(n), 2);
  double extent = 0;
  for (std::size_t i = 0; i < n; ++i) {
    centred.row(static_cast<Eigen::Index>(i)) = (points[i] - c).transpose();
    extent = std::max(extent, points[i].cwiseAbs().maxCoeff());
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  const Eigen::Vector2d s = svd.singularValues();  // descending
  if (!(s[0] > 0)) {
    *failed = Failure(Termination::kDegenerate, "all points are identical");
    return false;
  }
  if (s[1] < 1e-10 * s[0] || s[1] / std::sqrt(static_cast<double>(n)) < 1e-13 * extent) {
    *failed = Failure(Termination::kDegenerate, "points are collinear: no circle through them");
    return false;
  }
  out->centroid = c;
  out->scale = s.norm() / std::sqrt(static_cast<double>(n));
  out->points.resize(n);
  for (std::size_t i = 0; i < n; ++i) out->points[i] = (points[i] - c) / out->scale;
  return true;
}

double RmsDistance(const Points2& points, const Circle2& circle) {
  if (points.empty()) return 0;
  double s = 0;
  for (const auto& p : points) {
    const double d = (p - circle.center).norm() - circle.radius;
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(points.size()));
}

Result FromAlgebraic(const Eigen::Vector4d& abcd, const Normalized& frame, const Points2& original,
                     int iterations) {
  const double a = abcd[0], b = abcd[1], c = abcd[2], d = abcd[3];
  // In the normalised frame the points have unit rms radius about the origin, so a circle
  // through them has |B|, |C| ~ |A| and a line has A ~ 0 relative to (B, C).
  const double bc = std::hypot(b, c);
  const double disc = b * b + c * c - 4 * a * d;
  if (!std::isfinite(a) || !std::isfinite(bc) || !(std::abs(a) > 1e-12 * bc) || !(disc > 0)) {
    return Failure(Termination::kDegenerate,
                   "the best algebraic fit is a line: points are collinear to working precision");
  }
  Circle2 unit{Vec2(-b / (2 * a), -c / (2 * a)), std::sqrt(disc) / (2 * std::abs(a))};
  Result r;
  r.circle = frame.ToOriginal(unit);
  if (!r.circle.center.allFinite() || !std::isfinite(r.circle.radius)) {
    return Failure(Termination::kFailed, "non-finite circle");
  }
  r.summary.termination = Termination::kOptimal;
  r.summary.iterations = iterations;
  r.summary.inliers = static_cast<int>(original.size());
  r.summary.rms = RmsDistance(original, r.circle);
  return r;
}

}  // namespace castbench::circle
