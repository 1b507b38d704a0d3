#include "algorithms/segment/cgal_efficient_ransac.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <tuple>
#include <utility>
#include <vector>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"

namespace castbench::segment {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// The working-set index rides along: Efficient_RANSAC reorders its input range (its octree
// sorts the elements in place), so shape indices refer to the reordered range.
using PointWithNormal = std::tuple<Kernel::Point_3, Kernel::Vector_3, int>;
using PwnVector = std::vector<PointWithNormal>;
using PointMap = CGAL::Nth_of_tuple_property_map<0, PointWithNormal>;
using NormalMap = CGAL::Nth_of_tuple_property_map<1, PointWithNormal>;
using Traits =
    CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, PwnVector, PointMap, NormalMap>;
using EfficientRansac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using CgalPlane = CGAL::Shape_detection::Plane<Traits>;
using CgalCylinder = CGAL::Shape_detection::Cylinder<Traits>;

// CGAL's RANSAC draws from the process-wide default random generator: one detection at a
// time, reseeded each time, keeps the result a function of the seed.
std::mutex& RansacMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

Result CgalEfficientRansac::Segment(const Points3& P, const Normals3* N,
                                    const Options& options) const {
  Result result;
  Stopwatch watch;
  WorkingSet w;
  if (!Prepare(P, N, options, &w, &result)) {
    result.summary.seconds = watch.Seconds();
    return result;
  }
  Vec3 c = Vec3::Zero();
  for (const auto& p : w.points) c += p;
  c /= static_cast<double>(w.points.size());
  PwnVector pts;
  pts.reserve(w.points.size());
  for (std::size_t i = 0; i < w.points.size(); ++i) {
    const Vec3 q = w.points[i] - c;
    const Vec3& v = w.normals[i];
    pts.emplace_back(Kernel::Point_3(q.x(), q.y(), q.z()), Kernel::Vector_3(v.x(), v.y(), v.z()),
                     static_cast<int>(i));
  }
  std::vector<Proposal> proposals;
  {
    const std::lock_guard<std::mutex> lock(RansacMutex());
    CGAL::get_default_random() = CGAL::Random(
        static_cast<unsigned int>(DeriveSeed(options.seed, "cgal_efficient_ransac") & 0x7fffffff));
    EfficientRansac ransac;
    ransac.set_input(pts);
    ransac.add_shape_factory<CgalPlane>();
    ransac.add_shape_factory<CgalCylinder>();
    EfficientRansac::Parameters params;
    params.probability = 0.01;
    params.min_points = w.min_points;
    params.epsilon = w.epsilon;
    params.cluster_epsilon = 3 * w.spacing;
    params.normal_threshold = std::cos(options.normal_angle_deg * 3.14159265358979323846 / 180);
    ransac.detect(params);
    for (const auto& shape : ransac.shapes()) {
      Proposal p;
      if (dynamic_cast<const CgalPlane*>(shape.get()) != nullptr) {
        p.type = PrimitiveType::kPlane;
      } else if (const auto* cyl = dynamic_cast<const CgalCylinder*>(shape.get())) {
        if (!(cyl->radius() >= options.min_radius && cyl->radius() <= options.max_radius)) continue;
        p.type = PrimitiveType::kCylinder;
      } else {
        continue;
      }
      for (std::size_t i : shape->indices_of_assigned_points())
        p.indices.push_back(std::get<2>(pts[i]));
      std::sort(p.indices.begin(), p.indices.end());
      proposals.push_back(std::move(p));
    }
  }
  Complete(P, w, proposals, options, &result);
  result.summary.seconds = watch.Seconds();
  return result;
}

}  // namespace castbench::segment
