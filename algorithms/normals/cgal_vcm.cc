#include "algorithms/normals/cgal_vcm.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/property_map.h>
#include <CGAL/vcm_estimate_normals.h>

#include <utility>

#include "algorithms/normals/internal.h"
#include "algorithms/spatial/grid.h"

namespace castbench::normals {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointVector = std::pair<Kernel::Point_3, Kernel::Vector_3>;
}  // namespace

Termination CgalVcm::Compute(const Points3& P, const Options& options, Result* r) const {
  if (P.size() > options.vcm_max_points) {
    r->summary.message = std::to_string(P.size()) + " points exceed vcm_max_points = " +
                         std::to_string(options.vcm_max_points);
    return Termination::kRefused;
  }
  const double h = spatial::EstimateSpacing(P);
  r->summary.spacing = h;
  if (!(h > 0)) {
    r->summary.message = "no point spacing (all points coincide)";
    return Termination::kDegenerate;
  }
  const Vec3 origin = internal::Centroid(P);
  std::vector<PointVector> pts(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 q = P[i] - origin;
    pts[i].first = Kernel::Point_3(q.x(), q.y(), q.z());
  }
  // The triangulation's spatial sort shuffles with CGAL's default generator: reseed it, so the
  // same input gives the same bytes.
  CGAL::get_default_random() = CGAL::Random(0);
  CGAL::vcm_estimate_normals(
      pts, options.vcm_offset_spacings * h, options.vcm_convolve_spacings * h,
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointVector>())
          .normal_map(CGAL::Second_of_pair_property_map<PointVector>()));
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto& v = pts[i].second;
    const Vec3 n(v.x(), v.y(), v.z());
    if (!n.allFinite() || !(n.squaredNorm() > 0)) continue;
    r->normals[i] = n;
    r->valid[i] = 1;
  }
  return Termination::kFeasible;
}

}  // namespace castbench::normals
