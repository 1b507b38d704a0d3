// A small sampler of cylinder patches for the tests (the scanner-model generator lives in
// generators/ and is not used here): points uniform over an arc of the surface and an axial
// length, isotropic Gaussian noise, and a fraction of outliers uniform in the patch's
// bounding box grown by 5 mm. Normals are the exact outward surface normals (random unit
// vectors for outliers).
#pragma once

#include <cmath>
#include <numbers>

#include "algorithms/core/rng.h"
#include "algorithms/cylinder/fitter.h"

namespace castbench::testing {

struct CylinderSample {
  Points3 points;
  Normals3 normals;
};

inline CylinderSample SampleCylinder(const cylinder::Cylinder& c, double arc_deg, double length,
                                     int n, double sigma, double outlier_fraction,
                                     std::uint64_t seed, double phi0_deg = 0) {
  Rng rng(seed);
  const Vec3 a = c.axis.normalized();
  const Vec3 helper = std::fabs(a.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = a.cross(helper).normalized(), e2 = a.cross(e1);
  const double deg = std::numbers::pi / 180;
  CylinderSample s;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int i = 0; i < n; ++i) {
    const double phi = (phi0_deg + rng.Uniform(0, arc_deg)) * deg;
    const double z = rng.Uniform(-length / 2, length / 2);
    const Vec3 nrm = std::cos(phi) * e1 + std::sin(phi) * e2;
    Vec3 p = c.point + z * a + c.radius * nrm;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    if (sigma > 0) p += Vec3(rng.Normal(0, sigma), rng.Normal(0, sigma), rng.Normal(0, sigma));
    s.points.push_back(p);
    s.normals.push_back(nrm);
  }
  const int outliers = static_cast<int>(std::lround(outlier_fraction * n));
  for (int k = 0; k < outliers; ++k) {
    const auto i = static_cast<std::size_t>(rng.Below(static_cast<std::uint64_t>(n)));
    s.points[i] = Vec3(rng.Uniform(lo.x() - 5, hi.x() + 5), rng.Uniform(lo.y() - 5, hi.y() + 5),
                       rng.Uniform(lo.z() - 5, hi.z() + 5));
    s.normals[i] = Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
  }
  return s;
}

}  // namespace castbench::testing
