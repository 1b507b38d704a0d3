#include "algorithms/segment/cgal_region_growing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_point_set.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <mutex>
#include <utility>
#include <vector>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"

namespace castbench::segment {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// CGAL 5.5's region growing takes its square roots through Traits::Sqrt when the traits has
// one; its default prints "- wrong value: nan" to std::cout for every NaN (a leftover debug
// line, hit when a neighbourhood's cylinder fit degenerates: parallel normals give a zero
// mean axis). That corrupts a --json stdout. Same arithmetic here, quiet: a NaN stays NaN and
// the region tests reject it as before (is_part_of_region checks isnan).
struct QuietKernel : Kernel {
  struct Sqrt {
    Kernel::FT operator()(Kernel::FT v) const { return v < 0 ? 0 : std::sqrt(v); }
  };
  Sqrt sqrt_object() const { return {}; }
};
using PointWithNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
using PwnVector = std::vector<PointWithNormal>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
namespace PS = CGAL::Shape_detection::Point_set;
using NeighborQuery = PS::K_neighbor_query<Kernel, PwnVector, PointMap>;
using PlaneRegion = PS::Least_squares_plane_fit_region<QuietKernel, PwnVector, PointMap, NormalMap>;
using PlaneSorting =
    PS::Least_squares_plane_fit_sorting<QuietKernel, PwnVector, NeighborQuery, PointMap>;
// The cylinder pass runs over point indices. CGAL 5.5's Least_squares_cylinder_fit_region::
// update hands cylinder_fit a range whose items are copies (its lambda returns the item by
// value), and cylinder_fit binds `const Point_3& p0 = get(point_map, item)`: with a pair
// item and First_of_pair_property_map that reference dangles once the copy is gone (ASan:
// stack-use-after-scope in fitting.h), so the fit read dead stack and the regions it grew
// were not the points' cylinders. With an index as the item, get() returns a reference into
// our own vectors, which outlive the fit.
template <class V>
struct IndexMap {
  using key_type = std::size_t;
  using value_type = V;
  using reference = const V&;
  using category = boost::lvalue_property_map_tag;
  const std::vector<V>* values = nullptr;
  friend reference get(const IndexMap& m, std::size_t i) { return (*m.values)[i]; }
};
using IndexVector = std::vector<std::size_t>;
using IndexPointMap = IndexMap<Kernel::Point_3>;
using IndexNormalMap = IndexMap<Kernel::Vector_3>;
using IndexNeighborQuery = PS::K_neighbor_query<Kernel, IndexVector, IndexPointMap>;
using CylinderRegion =
    PS::Least_squares_cylinder_fit_region<QuietKernel, IndexVector, IndexPointMap, IndexNormalMap>;
using CylinderSorting =
    PS::Least_squares_cylinder_fit_sorting<QuietKernel, IndexVector, IndexNeighborQuery,
                                           IndexPointMap, IndexNormalMap>;

// The cylinder region shuffles its points with std::rand: one run at a time, reseeded.
std::mutex& RandMutex() {
  static std::mutex m;
  return m;
}

PwnVector ToCgal(const WorkingSet& w, const std::vector<int>& idx, const Vec3& c) {
  PwnVector pts;
  pts.reserve(idx.size());
  for (int i : idx) {
    const Vec3 q = w.points[i] - c;
    const Vec3& v = w.normals[i];
    pts.emplace_back(Kernel::Point_3(q.x(), q.y(), q.z()), Kernel::Vector_3(v.x(), v.y(), v.z()));
  }
  return pts;
}

}  // namespace

Result CgalRegionGrowing::Segment(const Points3& P, const Normals3* N,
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
  const std::size_t k = static_cast<std::size_t>(w.k);
  std::vector<Proposal> proposals;
  std::vector<int> all;
  for (std::size_t i = 0; i < w.points.size(); ++i)
    if (w.normals[i].squaredNorm() > 0) all.push_back(static_cast<int>(i));
  std::vector<char> taken(w.points.size(), 0);
  {
    // Cylinders on every point with a normal.
    const PwnVector pts = ToCgal(w, all, c);
    if (pts.size() >= w.min_points) {
      const std::lock_guard<std::mutex> lock(RandMutex());
      std::srand(
          static_cast<unsigned>(DeriveSeed(options.seed, "cgal_region_growing") & 0x7fffffff));
      std::vector<Kernel::Point_3> points;
      std::vector<Kernel::Vector_3> normals;
      points.reserve(pts.size());
      normals.reserve(pts.size());
      for (const auto& [p, n] : pts) {
        points.push_back(p);
        normals.push_back(n);
      }
      IndexVector ids(pts.size());
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
      const IndexPointMap pm{&points};
      const IndexNormalMap nm{&normals};
      IndexNeighborQuery nq(ids, k, pm);
      CylinderRegion region(ids, w.epsilon, options.normal_angle_deg, w.min_points,
                            options.min_radius, options.max_radius, pm, nm);
      CylinderSorting sorting(ids, nq, pm, nm);
      sorting.sort();
      CGAL::Shape_detection::Region_growing<IndexVector, IndexNeighborQuery, CylinderRegion,
                                            typename CylinderSorting::Seed_map>
          rg(ids, nq, region, sorting.seed_map());
      std::vector<std::vector<std::size_t>> regions;
      rg.detect(std::back_inserter(regions));
      for (const auto& reg : regions) {
        // With the fit reading the right points, CGAL's cylinder growing also takes flat
        // patches, which a cylinder of large radius fits within its distance threshold. A
        // region the shared model selection (FitBest) calls a plane goes back to the plane
        // pass, as the cylinder fit's failures sent every region there before.
        Proposal p;
        for (std::size_t i : reg) p.indices.push_back(all[i]);
        std::sort(p.indices.begin(), p.indices.end());
        Region best;
        if (!FitBest(w.points, &w.normals, p.indices, w.noise, options, &best) ||
            best.type != PrimitiveType::kCylinder)
          continue;
        p.type = PrimitiveType::kCylinder;
        for (int i : p.indices) taken[i] = 1;
        proposals.push_back(std::move(p));
      }
    }
  }
  {
    // Planes on what is left.
    std::vector<int> rest;
    for (int i : all)
      if (!taken[i]) rest.push_back(i);
    const PwnVector pts = ToCgal(w, rest, c);
    if (pts.size() >= w.min_points) {
      NeighborQuery nq(pts, k);
      PlaneRegion region(pts, w.epsilon, options.normal_angle_deg, w.min_points);
      PlaneSorting sorting(pts, nq);
      sorting.sort();
      CGAL::Shape_detection::Region_growing<PwnVector, NeighborQuery, PlaneRegion,
                                            typename PlaneSorting::Seed_map>
          rg(pts, nq, region, sorting.seed_map());
      std::vector<std::vector<std::size_t>> regions;
      rg.detect(std::back_inserter(regions));
      for (const auto& reg : regions) {
        Proposal p;
        p.type = PrimitiveType::kPlane;
        for (std::size_t i : reg) p.indices.push_back(rest[i]);
        std::sort(p.indices.begin(), p.indices.end());
        proposals.push_back(std::move(p));
      }
    }
  }
  Complete(P, w, proposals, options, &result);
  result.summary.seconds = watch.Seconds();
  return result;
}

}  // namespace castbench::segment
