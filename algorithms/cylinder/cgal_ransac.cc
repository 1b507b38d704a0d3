#include "algorithms/cylinder/cgal_ransac.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"

namespace castbench::cylinder {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointWithNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
using PwnVector = std::vector<PointWithNormal>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
using Traits =
    CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, PwnVector, PointMap, NormalMap>;
using EfficientRansac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using CgalCylinder = CGAL::Shape_detection::Cylinder<Traits>;

}  // namespace

Result CgalRansac::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Normals3 estimated;
  N = &NormalsOrEstimate(P, N, options, &estimated);
  const Vec3 c = Centroid(P);
  PwnVector pts;
  pts.reserve(P.size());
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 q = P[i] - c;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    const Vec3& v = (*N)[i];
    pts.emplace_back(Kernel::Point_3(q.x(), q.y(), q.z()), Kernel::Vector_3(v.x(), v.y(), v.z()));
  }
  CGAL::get_default_random() =
      CGAL::Random(static_cast<unsigned int>(DeriveSeed(options.seed, "cgal_ransac") & 0x7fffffff));
  EfficientRansac ransac;
  ransac.set_input(pts);
  ransac.add_shape_factory<CgalCylinder>();
  EfficientRansac::Parameters params;
  params.probability = 0.001;
  params.min_points = std::max<std::size_t>(6, P.size() / 5);
  params.epsilon = options.inlier_threshold;
  params.cluster_epsilon = (hi - lo).norm();  // one connected patch: no connectivity split
  params.normal_threshold = 0.9;
  ransac.detect(params);
  const CgalCylinder* best = nullptr;
  std::size_t best_count = 0;
  for (const auto& shape : ransac.shapes()) {
    const auto* cyl = dynamic_cast<const CgalCylinder*>(shape.get());
    if (cyl == nullptr) continue;
    const std::size_t count = shape->indices_of_assigned_points().size();
    if (count > best_count && cyl->radius() >= options.min_radius &&
        cyl->radius() <= options.max_radius) {
      best = cyl;
      best_count = count;
    }
  }
  if (best == nullptr || best_count < 6) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "RANSAC found no cylinder";
    return r;
  }
  const auto axis = best->axis();
  const auto p = axis.point(0);
  const auto d = axis.to_vector();
  r.cylinder.point = Vec3(p.x(), p.y(), p.z()) + c;
  r.cylinder.axis = Vec3(d.x(), d.y(), d.z());
  r.cylinder.radius = best->radius();
  r.summary.termination = Termination::kFeasible;
  Points3 used;
  used.reserve(best_count);
  // The indices refer to `pts`, which Efficient_RANSAC reorders (its octree sorts the range
  // in place), not to P.
  for (std::size_t i : best->indices_of_assigned_points()) {
    const auto& q = pts[i].first;
    used.push_back(Vec3(q.x(), q.y(), q.z()) + c);
  }
  Finish(P, used, options, &r);
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::cylinder
