#include "algorithms/segment/region_growing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include "algorithms/core/timer.h"
#include "algorithms/cylinder/fitter.h"
#include "algorithms/spatial/grid.h"

namespace castbench::segment {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kModelAt = 32;  // points before the region's primitive is fitted

struct Grown {
  std::vector<int> idx;
  Region model;
  bool has_model = false;
};

}  // namespace

Result RegionGrowing::Segment(const Points3& P, const Normals3* N, const Options& options) const {
  Result result;
  Stopwatch watch;
  WorkingSet w;
  if (!Prepare(P, N, options, &w, &result)) {
    result.summary.seconds = watch.Seconds();
    return result;
  }
  const std::size_t n = w.points.size();
  const bool subsampled = n < P.size();
  const int k = w.k;
  const double cos_smooth = std::cos(options.normal_angle_deg * kPi / 180);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return w.curvature[a] < w.curvature[b]; });
  std::vector<int> region_of(n, -1);  // -1 free, >= 0 region
  std::vector<int> stamp(n, -1);      // seed that last touched the point
  std::vector<Grown> regions;
  std::vector<int> queue;
  for (int seed : order) {
    if (region_of[seed] >= 0 || stamp[seed] >= 0 || w.normals[seed].squaredNorm() == 0) continue;
    Grown g;
    // The first model: the seed's tangent plane (its point and normal), so that the first
    // points are already held to the tolerance (a neighbourhood spanning both faces of a
    // thin wall would otherwise pass the smoothness test alone).
    g.model.type = PrimitiveType::kPlane;
    g.model.plane.point = w.points[seed];
    g.model.plane.normal = w.normals[seed].normalized();
    g.has_model = true;
    queue.assign(1, seed);
    stamp[seed] = seed;
    std::size_t next_fit = kModelAt, fitted_at = 0;
    std::size_t head = 0;
    for (int round = 0;; ++round) {
      for (; head < queue.size(); ++head) {
        const int i = queue[head];
        if (round == 0 || head >= g.idx.size()) g.idx.push_back(i);
        if (g.idx.size() >= next_fit) {
          Region m;
          if (FitBest(w.points, nullptr, g.idx, w.noise, options, &m)) {
            g.model = std::move(m);
            g.has_model = true;
            fitted_at = g.idx.size();
          }
          next_fit = 2 * g.idx.size();
        }
        const Vec3& ni = w.normals[i];
        for (int t = 0; t < k; ++t) {
          const int j = w.nbr[static_cast<std::size_t>(i) * k + t];
          if (j < 0) break;
          if (region_of[j] >= 0 || stamp[j] == seed) continue;
          const Vec3& nj = w.normals[j];
          if (nj.squaredNorm() == 0 || std::fabs(nj.dot(ni)) < cos_smooth) continue;
          if (g.has_model) {
            if (Distance(g.model, w.points[j]) > w.epsilon) continue;
            if (std::fabs(nj.dot(SurfaceNormal(g.model, w.points[j]))) < cos_smooth) continue;
          }
          stamp[j] = seed;
          queue.push_back(j);
        }
      }
      // The growth stalled. When the model was fitted on markedly fewer points than the
      // region has now (a plane's patch on a curved face stops where the sagitta exceeds the
      // tolerance), refit - possibly switching plane -> cylinder - and rescan the border.
      if (!g.has_model || round >= 8 || 10 * fitted_at >= 9 * g.idx.size()) break;
      Region m;
      if (!FitBest(w.points, nullptr, g.idx, w.noise, options, &m)) break;
      g.model = std::move(m);
      fitted_at = g.idx.size();
      next_fit = 2 * g.idx.size();
      // Rescan: every region point's neighbours again (queue entries past g.idx are new).
      queue = g.idx;
      head = 0;
    }
    // A region standing for fewer than min_points input points leaves its points free for
    // later regions. On a subsample, half of that: Complete's gate, as a cylinder's final
    // count then also takes in the free points Complete extends it over (on a full working
    // set it does not, and a strip of a cone that passed half the minimum grew into a
    // cylinder there).
    const double at_least = (subsampled ? 0.5 : 1.0) * static_cast<double>(options.min_points);
    if (Represented(w, g.idx) < at_least) continue;
    Region m;
    if (!FitBest(w.points, nullptr, g.idx, w.noise, options, &m)) continue;
    g.model = std::move(m);
    g.has_model = true;
    const int id = static_cast<int>(regions.size());
    for (int i : g.idx) region_of[i] = id;
    regions.push_back(std::move(g));
  }
  // Merge adjacent regions of the same primitive. Adjacent: points of the two within three
  // working spacings of each other (a face's regions can be parted by a row of unassigned
  // points, which neighbour edges alone would not bridge). Counted once per point and region.
  std::map<std::pair<int, int>, int> edges;
  {
    const double r = 3 * w.spacing, r2 = r * r;
    const spatial::Grid grid(w.points, r);
    std::vector<int> seen;
    for (std::size_t i = 0; i < n; ++i) {
      const int a = region_of[i];
      if (a < 0) continue;
      seen.clear();
      grid.ForEachInBox(w.points[i], r, [&](int j) {
        const int b = region_of[j];
        if (b < 0 || b == a || (w.points[j] - w.points[i]).squaredNorm() > r2) return true;
        if (std::find(seen.begin(), seen.end(), b) != seen.end()) return true;
        seen.push_back(b);
        ++edges[{std::min(a, b), std::max(a, b)}];
        return true;
      });
    }
  }
  std::vector<std::pair<int, std::pair<int, int>>> pairs;
  for (const auto& [ab, count] : edges) pairs.push_back({count, ab});
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<int> parent(regions.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& pr : pairs) {
    const int a = find(pr.second.first), b = find(pr.second.second);
    if (a == b) continue;
    Grown& ga = regions[a];
    Grown& gb = regions[b];
    PrimitiveType type = ga.model.type;
    if (!SamePrimitive(ga.model, gb.model)) {
      // Strips of a cylinder's wall narrow enough to lie within the noise of their tangent
      // planes (a small bore seen at a slant with 0.04 mm noise) grow as planes. A plane
      // beside a cylinder whose points lie on it, or two planes beside each other, are tried
      // as one cylinder; the joint refit below decides.
      if (ga.model.type == PrimitiveType::kCylinder && gb.model.type == PrimitiveType::kCylinder)
        continue;
      if (ga.model.type != gb.model.type) {
        const Grown& gc = ga.model.type == PrimitiveType::kCylinder ? ga : gb;
        const Grown& gp = ga.model.type == PrimitiveType::kCylinder ? gb : ga;
        double sum = 0;
        for (int i : gp.idx) sum += Distance(gc.model, w.points[i]);
        if (sum > w.epsilon * static_cast<double>(gp.idx.size())) continue;
      }
      type = PrimitiveType::kCylinder;
    }
    std::vector<int> uni = ga.idx;
    uni.insert(uni.end(), gb.idx.begin(), gb.idx.end());
    Region m;
    if (!FitPrimitive(w.points, nullptr, uni, type, options, &m)) continue;
    // The same primitive: within a quarter more than the worse part (or the noise). Planes
    // taken as one cylinder: no worse than the worse part, with no allowance (strips of a
    // cylinder fit it better than their tangent planes; a plane and a strip of another
    // surface do not).
    const double bound = type == ga.model.type && type == gb.model.type
                             ? 1.25 * std::max({ga.model.rms, gb.model.rms, w.noise})
                             : std::max(ga.model.rms, gb.model.rms);
    if (m.rms > bound) continue;
    ga.idx = std::move(uni);
    ga.model = std::move(m);
    gb.idx.clear();
    parent[b] = a;
  }
  std::vector<Proposal> proposals;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (find(static_cast<int>(r)) != static_cast<int>(r) || regions[r].idx.empty()) continue;
    Proposal p;
    p.indices = regions[r].idx;
    std::sort(p.indices.begin(), p.indices.end());
    p.type = regions[r].model.type;
    proposals.push_back(std::move(p));
  }
  Complete(P, w, proposals, options, &result);
  result.summary.seconds = watch.Seconds();
  return result;
}

}  // namespace castbench::segment
