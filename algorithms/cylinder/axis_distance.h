// Internal to the cylinder family: the distance of a point to the axis (x0, y0, 0) + s (a, b, 1)
// of a local frame (the start frame of an iterative fit), with its gradient in (x0, y0, a, b).
// Shared by ceres_lm (residual rho - r) and nlopt_minimum_zone (the band's radii).
#pragma once

#include "algorithms/core/types.h"

namespace castbench::cylinder {

// th = (x0, y0, a, b, ...); g (if not null) receives 4 partial derivatives.
inline double AxisDistance(const Vec3& x, const double* th, double* g) {
  const Vec3 D(th[2], th[3], 1.0);
  const Vec3 w(x.x() - th[0], x.y() - th[1], x.z());
  const double dd = D.squaredNorm();
  const double wd = w.dot(D);
  const Vec3 q = w - (wd / dd) * D;
  const double rho = q.norm();
  if (g) {
    Vec3 n = Vec3::Zero();
    if (rho > 0) n = q / rho;
    g[0] = -n.x();
    g[1] = -n.y();
    g[2] = -(wd / dd) * n.x();
    g[3] = -(wd / dd) * n.y();
  }
  return rho;
}

}  // namespace castbench::cylinder
