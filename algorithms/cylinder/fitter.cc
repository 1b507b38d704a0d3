#include "algorithms/cylinder/fitter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "algorithms/normals/normals.h"

namespace castbench::cylinder {

bool Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(tolerance > 0) || !std::isfinite(tolerance)) return fail("tolerance must be > 0");
  if (normals_k < 3) return fail("normals_k must be >= 3");
  if (!castbench::normals::Estimators().Contains(normals)) {
    if (why) *why = "unknown normals method '" + normals + "'";
    return false;
  }
  if (!(inlier_threshold > 0) || !std::isfinite(inlier_threshold))
    return fail("inlier_threshold must be > 0 (mm)");
  if (!(min_radius >= 0) || !(max_radius > min_radius) || !std::isfinite(max_radius))
    return fail("need 0 <= min_radius < max_radius (mm)");
  if (ransac_iterations < 1) return fail("ransac_iterations must be >= 1");
  if (!(loss_scale > 0) || !std::isfinite(loss_scale)) return fail("loss_scale must be > 0");
  if (!(mad_cutoff > 0) || !std::isfinite(mad_cutoff)) return fail("mad_cutoff must be > 0");
  return true;
}

double Residual(const Cylinder& c, const Vec3& x) {
  return (x - c.point).cross(c.axis).norm() - c.radius;
}

double Rms(const Cylinder& c, const Points3& P) {
  if (P.empty()) return 0;
  double s = 0;
  for (const auto& x : P) {
    const double r = Residual(c, x);
    s += r * r;
  }
  return std::sqrt(s / static_cast<double>(P.size()));
}

Cylinder Canonical(Cylinder c, const Vec3& reference) {
  c.axis.normalize();
  c.point += c.axis * c.axis.dot(reference - c.point);
  return c;
}

FitBound Bound(const Cylinder& c, const Points3& points, double sigma) {
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  FitBound b;
  const Vec3 a = c.axis.normalized();
  const Vec3 helper = std::fabs(a.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  b.e1 = a.cross(helper).normalized();
  b.e2 = a.cross(b.e1);
  b.point = c.point + a * a.dot(Centroid(points) - c.point);
  if (!(sigma > 0) || points.size() < 5 || !a.allFinite()) return b;
  Mat5 F = Mat5::Zero();
  for (const auto& x : points) {
    const Vec3 w = x - b.point;
    const double t = w.dot(a);
    const Vec3 q = w - t * a;
    if (!(q.norm() > 0)) continue;
    const Vec3 n = q.normalized();
    Vec5 J;
    J << -n.dot(b.e1), -n.dot(b.e2), -t * n.dot(b.e1), -t * n.dot(b.e2), -1.0;
    F += J * J.transpose();
  }
  const Eigen::LDLT<Mat5> ldlt(F);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * F.trace())) return b;
  b.covariance = ldlt.solve(Mat5::Identity()) * (sigma * sigma);
  const Mat5& C = b.covariance;
  b.axis_point_sd_mm = std::sqrt(std::max(0.0, C(0, 0) + C(1, 1)));
  b.axis_sd_deg = std::sqrt(std::max(0.0, C(2, 2) + C(3, 3))) * 180 / 3.14159265358979323846;
  b.radius_sd_mm = std::sqrt(std::max(0.0, C(4, 4)));
  return b;
}

Eigen::Matrix3d FitBound::PointCovariance() const {
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = e1;
  E.col(1) = e2;
  return E * covariance.topLeftCorner<2, 2>() * E.transpose();
}

Vec3 Centroid(const Points3& P) {
  Vec3 c = Vec3::Zero();
  for (const auto& x : P) c += x;
  return P.empty() ? c : Vec3(c / static_cast<double>(P.size()));
}

double AxisAngle(const Vec3& a, const Vec3& b) {
  const Vec3 u = a.normalized(), v = b.normalized();
  // atan2 of |u x v| and |u . v|: accurate for tiny angles, where acos loses digits.
  return std::atan2(u.cross(v).norm(), std::fabs(u.dot(v)));
}

double DistanceToAxis(const Cylinder& c, const Vec3& x) {
  return (x - c.point).cross(c.axis.normalized()).norm();
}

const Normals3& NormalsOrEstimate(const Points3& P, const Normals3* N, const Options& options,
                                  Normals3* storage) {
  if (N) return *N;
  normals::Options no;
  no.k = options.normals_k;
  *storage = normals::Estimators().Get(options.normals).Estimate(P, no).normals;
  return *storage;
}

bool CheckInput(const Points3& P, const Normals3* N, const Options& options, int min_points,
                Result* failed) {
  failed->cylinder = Cylinder{};
  std::string why;
  if (!options.IsValid(&why)) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = why;
    return false;
  }
  if (!AllFinite(P)) {
    failed->summary.termination = Termination::kInvalidInput;
    failed->summary.message = "non-finite point coordinates";
    return false;
  }
  if (N != nullptr) {
    if (N->size() != P.size()) {
      failed->summary.termination = Termination::kInvalidInput;
      failed->summary.message =
          "normals: " + std::to_string(N->size()) + " for " + std::to_string(P.size()) + " points";
      return false;
    }
    if (!AllFinite(*N)) {
      failed->summary.termination = Termination::kInvalidInput;
      failed->summary.message = "non-finite normals";
      return false;
    }
  }
  if (static_cast<int>(P.size()) < min_points) {
    failed->summary.termination = Termination::kDegenerate;
    failed->summary.message = "too few points: " + std::to_string(P.size()) + " (need " +
                              std::to_string(min_points) + ")";
    return false;
  }
  // Spread: eigenvalues of the scatter matrix. A line has one non-zero eigenvalue, a plane
  // two; a cylinder patch has a third of the order of its sagitta squared.
  const Vec3 c = Centroid(P);
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const auto& x : P) S += (x - c) * (x - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  const Vec3 ev = es.eigenvalues().cwiseMax(0.0);  // ascending
  if (!(ev(2) > 0)) {
    failed->summary.termination = Termination::kDegenerate;
    failed->summary.message = "all points coincide";
    return false;
  }
  if (ev(1) <= 1e-20 * ev(2)) {
    failed->summary.termination = Termination::kDegenerate;
    failed->summary.message = "points are collinear";
    return false;
  }
  if (ev(0) <= 1e-20 * ev(2)) {
    failed->summary.termination = Termination::kDegenerate;
    failed->summary.message = "points are coplanar (a plane has no cylinder axis)";
    return false;
  }
  return true;
}

void Finish(const Points3& P, const Points3& used, const Options& options, Result* r) {
  if (!IsUsable(r->summary.termination)) {
    r->cylinder = Cylinder{};
    return;
  }
  Cylinder& c = r->cylinder;
  const bool finite =
      c.point.allFinite() && c.axis.allFinite() && std::isfinite(c.radius) && c.axis.norm() > 0;
  if (!finite || !(c.radius > 0)) {
    r->summary.termination = Termination::kFailed;
    r->summary.message = "the fit produced a non-finite or non-positive cylinder";
    r->cylinder = Cylinder{};
    return;
  }
  c = Canonical(c, Centroid(P));
  // Noisy planes and lines pass the exact checks of CheckInput; a fit to them is not a
  // cylinder. Medians over all points, so that a few outliers do not decide: a plane that
  // explains the points about as well as the cylinder means no measurable curvature; a
  // radius within a few residuals of zero means a tube of noise around a line. On every
  // stride-th point (at most ~20,000): medians need no more.
  {
    const std::size_t stride = std::max<std::size_t>(1, P.size() / 20000);
    Vec3 m = Vec3::Zero();
    std::size_t count = 0;
    for (std::size_t i = 0; i < P.size(); i += stride, ++count) m += P[i];
    m /= static_cast<double>(count);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < P.size(); i += stride) S += (P[i] - m) * (P[i] - m).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
    const Vec3 nrm = es.eigenvectors().col(0);
    std::vector<double> plane, cyl;
    plane.reserve(count);
    cyl.reserve(count);
    for (std::size_t i = 0; i < P.size(); i += stride) {
      plane.push_back(std::fabs(nrm.dot(P[i] - m)));
      cyl.push_back(std::fabs(Residual(c, P[i])));
    }
    auto median = [](std::vector<double>& v) {
      auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
      std::nth_element(v.begin(), mid, v.end());
      return *mid;
    };
    const double med_plane = median(plane), med_cyl = median(cyl);
    if (med_plane <= 1.2 * med_cyl) {
      r->summary.termination = Termination::kDegenerate;
      r->summary.message =
          "the cylinder fits the points no better than a plane (median plane residual " +
          std::to_string(med_plane) + " mm, cylinder " + std::to_string(med_cyl) + " mm)";
      r->cylinder = Cylinder{};
      return;
    }
    if (c.radius <= 5 * med_cyl) {
      r->summary.termination = Termination::kDegenerate;
      r->summary.message = "the points are a line within their noise (radius " +
                           std::to_string(c.radius) + " mm, median residual " +
                           std::to_string(med_cyl) + " mm)";
      r->cylinder = Cylinder{};
      return;
    }
  }
  if (c.radius > options.max_radius) {
    r->summary.termination = Termination::kDegenerate;
    r->summary.message = "fitted radius " + std::to_string(c.radius) + " mm exceeds max_radius " +
                         std::to_string(options.max_radius) + " mm (no measurable curvature)";
    r->cylinder = Cylinder{};
    return;
  }
  r->summary.rms = Rms(c, used);
  r->summary.inliers = static_cast<long long>(used.size());
}

}  // namespace castbench::cylinder
