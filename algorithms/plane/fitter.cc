#include "algorithms/plane/fitter.h"

#include <cmath>

namespace castbench::plane {

bool Options::IsValid(std::string* why) const {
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

Vec3 SignConvention(const Vec3& normal) {
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(normal[i]) > std::abs(normal[k])) k = i;
  }
  return normal[k] < 0 ? Vec3(-normal) : normal;
}

bool CheckInput(const Points3& points, const Options& options, Result* failed) {
  std::string why;
  Termination t = Termination::kNotRun;
  if (!options.IsValid(&why)) {
    t = Termination::kInvalidInput;
  } else if (!AllFinite(points)) {
    t = Termination::kInvalidInput;
    why = "a point has a coordinate that is NaN or infinite";
  } else if (points.size() < 3) {
    t = Termination::kDegenerate;
    why = "a plane needs at least 3 points, got " + std::to_string(points.size());
  } else {
    return true;
  }
  *failed = Result{};
  failed->summary.termination = t;
  failed->summary.message = why;
  return false;
}

double RmsDistance(const Points3& points, const Plane& plane) {
  if (points.empty()) return 0;
  double s = 0;
  for (const auto& p : points) {
    const double d = plane.SignedDistance(p);
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(points.size()));
}

}  // namespace castbench::plane
