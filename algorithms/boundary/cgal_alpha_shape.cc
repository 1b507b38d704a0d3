// CGAL Alpha_shape_2 behind the boundary interface; CGAL's headers stay in this file.
#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "algorithms/boundary/local_frame.h"
#include "algorithms/boundary/methods.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::boundary {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vbb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Vb = CGAL::Alpha_shape_vertex_base_2<K, Vbb>;
using Fb = CGAL::Alpha_shape_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
using AlphaShape = CGAL::Alpha_shape_2<Dt>;

}  // namespace

Result CgalAlphaShape::Detect(const Points3& P, const Normals3& N, const Options& options) const {
  Result r;
  if (!CheckInput(P, N, options, &r)) return r;
  r.boundary.assign(P.size(), 0);
  const double a = options.alpha, T = options.tile;
  const double cos_cone = std::cos(options.tile_normal_deg * 3.14159265358979323846 / 180);
  // Tiles: cubes of edge T; each point belongs to the tile of its coordinates.
  Vec3 lo = P[0];
  for (const auto& p : P) lo = lo.cwiseMin(p);
  std::map<std::tuple<long, long, long>, std::vector<int>> tiles;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 t = (P[i] - lo) / T;
    tiles[{static_cast<long>(t.x()), static_cast<long>(t.y()), static_cast<long>(t.z())}].push_back(
        static_cast<int>(i));
  }
  std::vector<const std::vector<int>*> list;
  for (const auto& [key, members] : tiles) list.push_back(&members);
  const spatial::Grid grid(P, std::max(2 * a, T / 4));
  // Tiles in parallel: each writes r.boundary only for its own points.
  spatial::ParallelFor(
      list.size(), options.threads,
      [&](std::size_t b, std::size_t e) {
        for (std::size_t t = b; t < e; ++t) {
          const std::vector<int>& core = *list[t];
          Vec3 tlo = P[core[0]], thi = tlo;
          for (int i : core) {
            tlo = tlo.cwiseMin(P[i]);
            thi = thi.cwiseMax(P[i]);
          }
          const Vec3 centre = (tlo + thi) / 2;
          const double half = (thi - tlo).maxCoeff() / 2 + 2 * a;
          std::vector<int> region;
          grid.ForEachInBox(centre, half, [&](int j) {
            const Vec3 d = (P[j] - centre).cwiseAbs();
            if (d.x() <= (thi.x() - tlo.x()) / 2 + 2 * a &&
                d.y() <= (thi.y() - tlo.y()) / 2 + 2 * a &&
                d.z() <= (thi.z() - tlo.z()) / 2 + 2 * a)
              region.push_back(j);
            return true;
          });
          std::sort(region.begin(), region.end());
          std::vector<char> done(core.size(), 0);
          for (std::size_t s = 0; s < core.size(); ++s) {
            if (done[s]) continue;
            const Vec3 n = N[core[s]];
            if (n.squaredNorm() == 0) {
              done[s] = 1;
              continue;
            }
            Vec3 u, v;
            internal::Basis(n, &u, &v);
            std::vector<std::pair<K::Point_2, int>> pts;
            for (int j : region)
              if (std::abs(N[j].dot(n)) >= cos_cone) {
                const Vec3 d = P[j] - P[core[s]];
                pts.emplace_back(K::Point_2(u.dot(d), v.dot(d)), j);
              }
            std::vector<int> decide;  // the tile's own, not yet decided points of this group
            for (std::size_t k = s; k < core.size(); ++k)
              if (!done[k] && std::abs(N[core[k]].dot(n)) >= cos_cone) {
                done[k] = 1;
                decide.push_back(core[k]);
              }
            std::sort(decide.begin(), decide.end());
            Dt dt;
            dt.insert(pts.begin(), pts.end());
            AlphaShape shape(dt, K::FT(a * a), AlphaShape::GENERAL);
            for (auto vit = shape.finite_vertices_begin(); vit != shape.finite_vertices_end();
                 ++vit) {
              const int j = vit->info();
              if (!std::binary_search(decide.begin(), decide.end(), j)) continue;
              const auto cls = shape.classify(vit);
              bool on = cls == AlphaShape::REGULAR;
              if (cls == AlphaShape::SINGULAR) {
                auto ec = shape.incident_edges(vit), end = ec;
                if (ec != nullptr) do {
                    if (!shape.is_infinite(ec) && shape.classify(*ec) != AlphaShape::EXTERIOR)
                      on = true;
                  } while (!on && ++ec != end);
              }
              r.boundary[static_cast<std::size_t>(j)] = on ? 1 : 0;
            }
          }
        }
      },
      /*min_items=*/2);
  Finish(&r);
  return r;
}

}  // namespace castbench::boundary
