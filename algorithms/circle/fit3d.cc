#include "algorithms/circle/fit3d.h"

#include <cmath>

namespace castbench::circle {

void PlaneBasis(const Vec3& n, Vec3* u, Vec3* v) {
  // Cross with the coordinate axis least aligned with n.
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(n[i]) < std::abs(n[k])) k = i;
  }
  *u = n.cross(Vec3::Unit(k)).normalized();
  *v = n.cross(*u);
}

double RmsDistance3(const Points3& points, const Circle3& c) {
  if (points.empty()) return 0;
  double s = 0;
  for (const auto& p : points) {
    const Vec3 d = p - c.center;
    const double h = d.dot(c.normal);
    const double rho = (d - h * c.normal).norm();
    s += h * h + (rho - c.radius) * (rho - c.radius);
  }
  return std::sqrt(s / static_cast<double>(points.size()));
}

Result3 Fit3D(const Fitter& fitter, const plane::Fitter& plane_fitter, const Points3& points,
              const Options& options, bool plane_inliers_only) {
  Result3 out;
  std::string why;
  if (!options.IsValid(&why)) {
    out.summary.termination = Termination::kInvalidInput;
    out.summary.message = why;
    return out;
  }
  plane::Options po;
  po.seed = options.seed;
  po.ransac_threshold = options.ransac_threshold;
  po.ransac_max_trials = options.ransac_max_trials;
  po.ransac_confidence = options.ransac_confidence;
  const plane::Result pr = plane_fitter.Fit(points, po);
  if (!IsUsable(pr.summary.termination)) {
    out.summary.termination = pr.summary.termination;
    out.summary.message = "plane of the circle: " + pr.summary.message;
    return out;
  }
  Vec3 u, v;
  PlaneBasis(pr.plane.normal, &u, &v);
  Points2 flat;
  flat.reserve(points.size());
  for (const auto& p : points) {
    const Vec3 d = p - pr.plane.point;
    if (plane_inliers_only && !(std::abs(d.dot(pr.plane.normal)) <= options.ransac_threshold))
      continue;
    flat.emplace_back(d.dot(u), d.dot(v));
  }
  const Result r2 = fitter.Fit(flat, options);
  out.summary = r2.summary;
  if (!IsUsable(r2.summary.termination)) return out;
  out.circle.center = pr.plane.point + r2.circle.center.x() * u + r2.circle.center.y() * v;
  out.circle.normal = pr.plane.normal;
  out.circle.radius = r2.circle.radius;
  out.summary.rms = RmsDistance3(points, out.circle);
  return out;
}

Result3 Fit3D(const std::string& method, const Points3& points, const Options& options) {
  const std::string plane_method = method == "ransac" ? "ransac" : "least_squares";
  return Fit3D(Fitters().Get(method), plane::Fitters().Get(plane_method), points, options,
               method == "ransac");
}

}  // namespace castbench::circle
