// Internal to the boundary family: a deterministic tangent-plane basis and the projected
// neighbourhood Q of a point (points within 3D distance `radius`, 2 alpha for the paper's
// test, projected onto the plane, those coinciding with p in the plane dropped).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "algorithms/core/types.h"
#include "algorithms/spatial/grid.h"

namespace castbench::boundary::internal {

inline void Basis(const Vec3& n, Vec3* u, Vec3* v) {
  // Same rule as circle::PlaneBasis: the coordinate axis least aligned with n, crossed.
  int a = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(n(j)) < std::abs(n(a))) a = j;
  *u = n.cross(Vec3::Unit(a)).normalized();
  *v = n.cross(*u);
}

constexpr double kCoincident2 = 1e-20;  // mm^2: projected distance below which q is p

// Options::same_surface_deg: whether the offset d = q - p lies near p's tangent plane (unit
// normal n). Always true when the test is off (slope < 0).
struct SameSurface {
  double slope = -1, tolerance = 0;
  SameSurface() = default;
  SameSurface(double deg, double tol) {
    if (deg > 0) {
      slope = std::tan(deg * 3.14159265358979323846 / 180);
      tolerance = tol;
    }
  }
  bool operator()(const Vec3& n, const Vec3& d) const {
    if (slope < 0) return true;
    const double z = n.dot(d);
    const double t2 = std::max(0.0, d.squaredNorm() - z * z);
    const double lim = slope * std::sqrt(t2) + tolerance;
    return z * z <= lim * lim;
  }
};

inline void ProjectedNeighbourhood(const spatial::Grid& grid, const Points3& P, int i,
                                   const Vec3& u, const Vec3& v, double radius,
                                   std::vector<Vec2>* Q, const SameSurface& same = {}) {
  Q->clear();
  const Vec3& p = P[i];
  const double r2 = radius * radius;
  grid.ForEachInBox(p, radius, [&](int j) {
    if (j == i) return true;
    const Vec3 d = P[j] - p;
    if (d.squaredNorm() > r2) return true;
    if (!same(u.cross(v), d)) return true;
    const Vec2 q(u.dot(d), v.dot(d));
    if (q.squaredNorm() > kCoincident2) Q->push_back(q);
    return true;
  });
}

}  // namespace castbench::boundary::internal
