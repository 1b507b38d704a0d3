// Circles in space: fit a plane, express the points in an orthonormal frame of that plane,
// fit a 2D circle there with any circle method, and map the centre back. The plane is the
// least-squares plane, or the RANSAC plane (same threshold and seed) for the ransac method,
// so off-plane outliers do not tilt it; the ransac method's circle is then fitted to that
// plane's inliers only (within the threshold), as a circle in space has them: samples off the
// plane, projected into it, would otherwise count (a bore's wall below its rim).
#pragma once

#include <string>

#include "algorithms/circle/fitter.h"
#include "algorithms/plane/fitter.h"

namespace castbench::circle {

struct Circle3 {
  Vec3 center = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit, sign as plane::SignConvention
  double radius = 0;
};

struct Result3 {
  Circle3 circle;   // valid iff IsUsable(summary.termination)
  Summary summary;  // rms: 3D distance sqrt(h² + (ρ - r)²) from each point to the circle
};

// plane_inliers_only: the circle from the points within options.ransac_threshold of the plane.
Result3 Fit3D(const Fitter& fitter, const plane::Fitter& plane_fitter, const Points3& points,
              const Options& options, bool plane_inliers_only = false);

// By registry name: the circle method `method` with the plane method described above.
Result3 Fit3D(const std::string& method, const Points3& points, const Options& options);

// An orthonormal basis (u, v) of the plane with normal n, with u × v = n; deterministic.
void PlaneBasis(const Vec3& n, Vec3* u, Vec3* v);

// Root mean square 3D distance of the points to the circle.
double RmsDistance3(const Points3& points, const Circle3& circle);

}  // namespace castbench::circle
