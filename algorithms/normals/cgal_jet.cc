#include "algorithms/normals/cgal_jet.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>

#include <utility>

#include "algorithms/normals/internal.h"
#include "algorithms/spatial/parallel.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace castbench::normals {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointVector = std::pair<Kernel::Point_3, Kernel::Vector_3>;
}  // namespace

Termination CgalJet::Compute(const Points3& P, const Options& options, Result* r) const {
  const int needed = (options.jet_degree + 1) * (options.jet_degree + 2) / 2;
  const int k = std::min(options.k, static_cast<int>(P.size()));
  if (k < needed) {
    r->summary.message = "a jet of degree " + std::to_string(options.jet_degree) + " needs " +
                         std::to_string(needed) + " neighbours, k = " + std::to_string(k);
    return Termination::kDegenerate;
  }
  const Vec3 origin = internal::Centroid(P);
  std::vector<PointVector> pts(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 q = P[i] - origin;
    pts[i].first = Kernel::Point_3(q.x(), q.y(), q.z());
  }
  const auto np = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointVector>())
                      .normal_map(CGAL::Second_of_pair_property_map<PointVector>())
                      .degree_fitting(static_cast<unsigned>(options.jet_degree));
#ifdef CGAL_LINKED_WITH_TBB
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(spatial::ResolveThreads(options.threads)));
  CGAL::jet_estimate_normals<CGAL::Parallel_tag>(pts, static_cast<unsigned>(k), np);
#else
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(pts, static_cast<unsigned>(k), np);
#endif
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
