#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>

#include "algorithms/boundary/local_frame.h"
#include "algorithms/boundary/methods.h"
#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::boundary {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// The prefilter's sectors: 16 of 22.5 degrees, sector s holding the directions from s x 22.5
// to (s + 1) x 22.5 degrees.
constexpr unsigned kAllSectors = 0xFFFFu;

// Sector (0..15) of the direction (x, y); a direction on a border (to rounding) goes either
// way, which the prefilter allows (kSpanCos2's margin). Without branches: the prefilter's
// witnesses fall in any sector.
inline int Sector(double x, double y) {
  constexpr double kTan = 0.41421356237309503;  // tan 22.5 degrees
  const double ax = std::abs(x), ay = std::abs(y);
  // In the quadrant: 0 below 22.5 degrees from its first axis, ..., 3 from 67.5 degrees.
  const int t = int{ay >= kTan * ax} + int{ay >= ax} + int{ax <= kTan * ay};
  // Quadrants x >= 0, y >= 0; x < 0, y >= 0; x >= 0, y < 0; x < 0, y < 0.
  constexpr int kBase[4] = {0, 7, 15, 8}, kSign[4] = {1, -1, -1, 1};
  const int q = 2 * int{y < 0} + int{x < 0};
  return kBase[q] + kSign[q] * t;
}

// A neighbour in sector s whose closed interval of blocked centre directions has half-width
// w >= (j + 1) x 22.5 degrees covers the whole of sectors s - j .. s + j (its direction lies
// in sector s, so the interval reaches j sectors beyond either end of it). cos w = c (c as in
// BlockedInterval, > 0, so w < 90 degrees and j <= 2); kSpanCos2[j] = cos^2((j + 1) x 22.5
// degrees + 1e-6 rad), the margin covering a direction rounded into the next sector.
constexpr double kSpanCos2[3] = {0.85355268348579, 0.49999900000000, 0.14644590230065};

// The sectors s - j .. s + j (mod 16).
constexpr unsigned Span(int s, int j) {
  const unsigned run = (1u << (2 * j + 1)) - 1;  // 2j + 1 bits from s - j
  const int first = (s - j + 16) % 16;
  const unsigned wide = run << first;  // up to bit 30
  return (wide | (wide >> 16)) & kAllSectors;
}

// kSpans[r][s]: nothing for r = 0, else Span(s, r - 1).
struct SpanTable {
  unsigned v[4][16];
};
constexpr SpanTable MakeSpans() {
  SpanTable t{};
  for (int s = 0; s < 16; ++s) {
    t.v[0][s] = 0;
    for (int j = 0; j < 3; ++j) t.v[j + 1][s] = Span(s, j);
  }
  return t;
}
constexpr SpanTable kSpans = MakeSpans();

// Centres at distance rho >= alpha from p: c(theta) = p + rho (cos theta, sin theta). A
// neighbour q at distance d, angle phi, lies within alpha of c(theta) iff
// cos(theta - phi) >= (rho^2 + d^2 - alpha^2) / (2 rho d): the closed interval
// [phi - w, phi + w], w = acos of that (rho = alpha: acos(d / 2 alpha)); k = rho^2 - alpha^2.
// p is marked iff the intervals leave a gap on the circle of centres (an empty disc exists).

// q's closed interval of blocked centre directions [lo, lo + 2w], lo in [0, 2 pi); false if q
// blocks none (rho > alpha only).
inline bool BlockedInterval(const Vec2& q, double alpha, double rho, double k, double* lo,
                            double* hi) {
  const double d2 = q.squaredNorm();
  const double d = std::sqrt(d2);
  double c;
  if (k == 0) {
    c = std::min(1.0, d / (2 * alpha));
  } else {
    c = (k + d2) / (2 * rho * d);
    if (c > 1) return false;
  }
  const double w = std::acos(c);
  double a = std::atan2(q.y(), q.x()) - w;
  if (a < 0) a += kTwoPi;
  if (a < 0) a += kTwoPi;
  *lo = a;
  *hi = a + 2 * w;
  return true;
}

// The open arcs of centre directions no interval of Q covers (the complement of the union of
// closed intervals), as (x, y) with x < y inside [a0, a0 + 2 pi).
void FreeArcs(const std::vector<Vec2>& Q, double alpha, double rho,
              std::vector<std::pair<double, double>>* iv,
              std::vector<std::pair<double, double>>* arcs) {
  iv->clear();
  arcs->clear();
  const double k = rho * rho - alpha * alpha;
  for (const Vec2& q : Q) {
    double lo, hi;
    if (BlockedInterval(q, alpha, rho, k, &lo, &hi)) iv->emplace_back(lo, hi);
  }
  if (iv->empty()) {
    arcs->emplace_back(0.0, kTwoPi);
    return;
  }
  std::sort(iv->begin(), iv->end());
  const double a0 = (*iv)[0].first;
  double cur = (*iv)[0].second;
  for (const auto& [a, b] : *iv)  // wrapped parts cover [a0, b - 2 pi]
    if (b - kTwoPi > cur) cur = b - kTwoPi;
  for (std::size_t j = 1; j < iv->size(); ++j) {
    if ((*iv)[j].first > cur) arcs->emplace_back(cur, (*iv)[j].first);
    cur = std::max(cur, (*iv)[j].second);
  }
  if (cur < a0 + kTwoPi) arcs->emplace_back(cur, a0 + kTwoPi);
}

// Per open arc, its middle centre and the squared reach alpha + rho * half-width: the centres
// of an arc lie within rho * half-width of its middle centre (chord <= arc), so a point farther
// than the reach from it blocks none of the arc.
using ArcReach = std::vector<std::pair<Vec2, double>>;
void Reach(const std::vector<std::pair<double, double>>& arcs, double alpha, double rho,
           ArcReach* out) {
  out->clear();
  for (const auto& [x, y] : arcs) {
    const double mid = (x + y) / 2, half = (y - x) / 2;
    const double reach = alpha + rho * half;
    out->emplace_back(Vec2(rho * std::cos(mid), rho * std::sin(mid)), reach * reach);
  }
}

// Removes q's blocked interval from the arcs (each shifted copy by -2 pi, 0, 2 pi); `near`,
// the arcs' Reach, is kept up to date.
void Subtract(const Vec2& q, double alpha, double rho, double k,
              std::vector<std::pair<double, double>>* arcs,
              std::vector<std::pair<double, double>>* tmp, ArcReach* near) {
  double lo, hi;
  bool have = false;
  for (const auto& [cm, reach2] : *near) {
    if ((q - cm).squaredNorm() <= reach2) {
      have = true;
      break;
    }
  }
  if (!have || !BlockedInterval(q, alpha, rho, k, &lo, &hi)) return;
  tmp->clear();
  for (const auto& arc : *arcs) {
    std::pair<double, double> pieces[4];
    int np = 1;
    pieces[0] = arc;
    for (double shift : {-kTwoPi, 0.0, kTwoPi}) {
      const double l = lo + shift, h = hi + shift;
      int nn = 0;
      std::pair<double, double> next[4];
      for (int t = 0; t < np; ++t) {
        const auto [x, y] = pieces[t];
        if (h < x || l > y) {  // closed [l, h] misses the open (x, y); touching an end
                               // (h == x or l == y) leaves it whole below
          next[nn++] = pieces[t];
          continue;
        }
        if (l > x) next[nn++] = {x, l};
        if (h < y) next[nn++] = {h, y};
      }
      np = nn;
      for (int t = 0; t < np; ++t) pieces[t] = next[t];
    }
    for (int t = 0; t < np; ++t) tmp->push_back(pieces[t]);
  }
  arcs->swap(*tmp);
  Reach(*arcs, alpha, rho, near);
}

// The sampling's gap at a point: in p's tangent plane, among its same-surface neighbours
// within a, the distance d1 to the nearest and d2 to the nearest in a direction more than
// 60 degrees from the first (the next row of a lattice, whose rows a steep view or a line
// scanner spreads apart); a where none is found. 0 without a normal; `scratch` is reused.
double AcrossGap(const Points3& P, const Normals3& N, const spatial::Grid& grid,
                 const internal::SameSurface& same, double a, std::size_t i,
                 std::vector<std::pair<double, Vec2>>* scratch) {
  if (N[i].squaredNorm() == 0) return 0;
  Vec3 u, v;
  internal::Basis(N[i], &u, &v);
  const Vec3& p = P[i];
  auto& q = *scratch;
  q.clear();
  grid.ForEachInBox(p, a, [&](int j) {
    const Vec3 d = P[j] - p;
    if (static_cast<std::size_t>(j) == i || d.squaredNorm() > a * a || !same(N[i], d)) return true;
    const Vec2 e(u.dot(d), v.dot(d));
    if (e.squaredNorm() > internal::kCoincident2) q.emplace_back(e.squaredNorm(), e);
    return true;
  });
  if (q.empty()) return a;
  const auto first = std::min_element(
      q.begin(), q.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  const Vec2 e1 = first->second / std::sqrt(first->first);
  double best = a * a;
  for (const auto& [d2, e] : q)
    if (d2 < best && std::abs(e1.dot(e)) < 0.5 * std::sqrt(d2)) best = d2;
  return std::sqrt(best);
}

// The local spacing about every point for sweep_rolling_band: the median nearest-neighbour
// distance (3D, the statistic spatial::EstimateSpacing takes over the whole cloud) of up to
// three points of each cell of `grid`, pooled over the cells in the box of half-edge alpha / 2
// about the cell's first point (about 27 cells, some 80 distances); h where none is measured.
// The band's clearance is band_spacings x this spacing, so a rim's samples lie as deep behind
// its edge, in spacings, wherever it is: a scene whose faces are sampled unevenly (a curved
// body's sides seen at a slant, the far end of a tilted plate) has a cloud spacing between
// theirs, and a clearance of band_spacings x that set a denser face's rims deeper, in its own
// spacings, than the rim-bias calibration (holes.cc, on plates sampled evenly) assumes.
std::vector<double> LocalSpacings(const Points3& P, const spatial::Grid& grid,
                                  const Options& options, double h) {
  const auto& runs = grid.runs();
  const auto& order = grid.order();
  constexpr int kPerCell = 3;
  std::vector<double> nn(runs.size() * kPerCell, -1.0);  // -1: not measured
  spatial::ParallelFor(runs.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      const auto& run = runs[k];
      const std::uint32_t count = run.end - run.begin;
      for (std::uint32_t s = 0; s < std::min<std::uint32_t>(count, kPerCell); ++s) {
        const std::size_t i = static_cast<std::size_t>(order[run.begin + s * count / kPerCell]);
        const Vec3& p = P[i];
        double best = std::numeric_limits<double>::infinity();
        // Boxes of half-edge 1.5 h doubling to 12 h: a nearest neighbour beyond the box's
        // half-edge may not be the nearest, so the next box is searched.
        for (double r = 1.5 * h; r <= 12 * h && !(best <= r); r *= 2) {
          best = std::numeric_limits<double>::infinity();
          grid.ForEachInBox(p, r, [&](int j) {
            const double d2 = (P[j] - p).squaredNorm();
            if (static_cast<std::size_t>(j) != i && d2 > 0 && d2 < best * best)
              best = std::sqrt(d2);
            return true;
          });
        }
        if (best <= 12 * h) nn[k * kPerCell + s] = best;
      }
    }
  });
  std::vector<double> spacing(P.size(), h);
  spatial::ParallelFor(runs.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<double> pool;
    for (std::size_t k = lo; k < hi; ++k) {
      const auto& run = runs[k];
      if (options.decide) {  // only where a point is tested
        bool any = false;
        for (std::uint32_t t = run.begin; t < run.end && !any; ++t)
          any = (*options.decide)[order[t]] != 0;
        if (!any) continue;
      }
      pool.clear();
      grid.ForEachRunInBox(P[order[run.begin]], options.alpha / 2, [&](const auto& near) {
        const std::size_t m = static_cast<std::size_t>(&near - runs.data());
        for (int s = 0; s < kPerCell; ++s)
          if (nn[m * kPerCell + s] > 0) pool.push_back(nn[m * kPerCell + s]);
        return true;
      });
      if (pool.empty()) continue;
      // The median (the lower middle of an even count).
      const auto mid = pool.begin() + static_cast<long>((pool.size() - 1) / 2);
      std::nth_element(pool.begin(), mid, pool.end());
      for (std::uint32_t t = run.begin; t < run.end; ++t) spacing[order[t]] = *mid;
    }
  });
  return spacing;
}

// The local band of every point for sweep_rolling_band: band_spacings x the local gap, the
// median of AcrossGap (within min(alpha, 4 h): rows up to 4 spacings apart, a view 75 degrees
// off) over up to three points of each cell of `grid`, where that gap exceeds 1.25 h; 0
// elsewhere (the band of the local spacing applies: a lattice seen head-on has gap h, and
// smaller excesses are the estimate's scatter over noise and perspective, not the sampling's
// rows). h is the cell's local spacing (LocalSpacings).
std::vector<double> LocalBands(const Points3& P, const Normals3& N, const spatial::Grid& grid,
                               const internal::SameSurface& same, const Options& options,
                               const std::vector<double>& spacing) {
  std::vector<double> band(P.size(), 0.0);
  const auto& runs = grid.runs();
  const auto& order = grid.order();
  spatial::ParallelFor(runs.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<std::pair<double, Vec2>> scratch;
    for (std::size_t k = lo; k < hi; ++k) {
      const auto& run = runs[k];
      if (options.decide) {  // a band only where a point is tested
        bool any = false;
        for (std::uint32_t t = run.begin; t < run.end && !any; ++t)
          any = (*options.decide)[order[t]] != 0;
        if (!any) continue;
      }
      double g[3];
      int n = 0;
      const double h = spacing[order[run.begin]];
      const double cut = 1.25 * h, reach = std::min(options.alpha, 4 * h);
      for (std::uint32_t t = run.begin; t < run.end && n < 3; ++t) {
        const double gap = AcrossGap(P, N, grid, same, reach, order[t], &scratch);
        if (gap > 0) g[n++] = gap;
        // Two on the same side of the cut: the median of three is too, and only its side
        // matters below the cut.
        if (n == 2 && g[0] <= cut && g[1] <= cut) break;
      }
      if (n == 0) continue;
      // The median of n <= 3 (the lower middle of two).
      const double mid = n == 1 ? g[0]
                         : n == 2
                             ? std::min(g[0], g[1])
                             : std::max(std::min(g[0], g[1]), std::min(std::max(g[0], g[1]), g[2]));
      if (!(mid > cut)) continue;
      const double b = options.band_spacings * mid;
      for (std::uint32_t t = run.begin; t < run.end; ++t) band[order[t]] = b;
    }
  });
  return band;
}

// The sweep over every point for the circle of centres at distance alpha and, with_band, the
// ones at alpha + the global band and alpha + the local band (LocalBands, unless options.band
// is set): a point is marked 1 if one of the first two leaves a gap, 2 if only the third does.
Result Sweep(const Points3& P, const Normals3& N, const Options& options, bool with_band,
             double h) {
  Result r;
  if (!CheckInput(P, N, options, &r)) return r;
  r.boundary.assign(P.size(), 0);
  const double a = options.alpha;
  const double pre_r = a / 2;  // prefilter box: every point in it is within 0.87 alpha
  const spatial::Grid grid(P, a / 2, nullptr, options.threads);
  const internal::SameSurface same(options.same_surface_deg, options.same_surface_tolerance);
  // Circles of centres per point: alpha; alpha + the band (options.band, else band_spacings x
  // the local spacing, LocalSpacings); alpha + the point's band across the sampling's rows
  // where that is wider (LocalBands, marks 2).
  std::vector<double> spacings, bands;
  if (with_band && !(options.band > 0)) {
    spacings = LocalSpacings(P, grid, options, h);
    bands = LocalBands(P, N, grid, same, options, spacings);
  }
  // Prefilter witnesses on a dense cloud (more than 8 samples per alpha/2 cell on average, 2
  // per alpha/4 cell): the first sample of each alpha/4 cell first (of the caller's grid,
  // Options::thin_grid, when its cell lies between alpha / 8 and alpha / 4). Any sample is a
  // valid witness, so a point they cover is interior as before; one they leave uncovered is
  // tried with every sample, then exactly. The marks do not change, only the work: most
  // interior points are covered by a few of their neighbours.
  std::optional<spatial::Grid> own_thin;
  const spatial::Grid* thin = nullptr;
  if (grid.stored() > 8 * grid.runs().size()) {
    const spatial::Grid* given = options.thin_grid;
    if (given != nullptr && &given->points() == &P && given->cell() >= a / 8 &&
        given->cell() <= a / 4) {
      thin = given;
    } else {
      own_thin.emplace(P, a / 4, nullptr, options.threads);
      thin = &*own_thin;
    }
  }
  std::atomic<std::size_t> tested{0};
  spatial::ParallelFor(P.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<std::pair<Vec2, double>> Far;  // projection, squared 3D distance
    std::vector<Vec2> Q1;
    std::vector<std::pair<double, double>> iv, arcs, tmp, thin_arcs[3];
    ArcReach near;
    std::size_t local_tested = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      if (N[i].squaredNorm() == 0 || (options.decide && !(*options.decide)[i])) continue;
      const double local = bands.empty() ? 0.0 : bands[i];
      const double clearance = options.band > 0
                                   ? options.band
                                   : options.band_spacings * (spacings.empty() ? h : spacings[i]);
      const double rhos[3] = {a, a + clearance, a + local};
      const std::size_t m = !with_band ? 1 : local > clearance ? 3 : 2;
      double k[3];
      for (std::size_t t = 0; t < 3; ++t) k[t] = rhos[t] * rhos[t] - a * a;
      const double reach = rhos[m - 1] + a;  // farthest neighbour that can block (3D)
      Vec3 u, v;
      internal::Basis(N[i], &u, &v);
      const Vec3& p = P[i];
      // Prefilter, per circle of centres: neighbours whose intervals cover all 16 sectors
      // (Span) cover it. w >= (j + 1) x 22.5 degrees iff c <= cos((j + 1) x 22.5 degrees), c =
      // (rho^2 - alpha^2 + s^2) / (2 rho s) (s the projected distance; for rho = alpha,
      // s / (2 alpha)), compared in squares.
      // Witnesses are taken in three rings: within 0.87 alpha (the box of half-edge alpha / 2),
      // thinned first on a dense cloud; then, where those leave a sector open (a sparse cloud,
      // or near a border), in the box of half-edge alpha within 2 alpha, the neighbours the
      // exact test's first step takes. A circle past the m-th is covered from the start.
      auto in_box = [a](const Vec3& d) {
        return std::abs(d.x()) <= a && std::abs(d.y()) <= a && std::abs(d.z()) <= a &&
               d.squaredNorm() <= 4 * a * a;
      };
      unsigned mask[3] = {0, m > 1 ? 0 : kAllSectors, m > 2 ? 0 : kAllSectors};  // per circle
      unsigned full = 0;
      bool wide = false;  // the third ring
      auto witness = [&](int j) {
        const Vec3 d = P[j] - p;
        const double x = u.dot(d), y = v.dot(d);
        const double s2 = x * x + y * y;
        if (s2 <= internal::kCoincident2 || (wide ? !in_box(d) : d.squaredNorm() > 0.75 * a * a))
          return true;
        if (!same(N[i], d)) return true;
        const int sector = Sector(x, y);
        unsigned all = kAllSectors;
        for (std::size_t t = 0; t < 3; ++t) {
          const double lhs = k[t] + s2, l2 = lhs * lhs;  // lhs > 0
          const double r2 = 4 * rhos[t] * rhos[t] * s2;  // c <= C iff l2 <= r2 C^2
          // 0: w < 22.5 degrees; else j + 1.
          const int span = int{l2 <= r2 * kSpanCos2[0]} + int{l2 <= r2 * kSpanCos2[1]} +
                           int{l2 <= r2 * kSpanCos2[2]};
          mask[t] |= kSpans.v[span][sector];
          all &= mask[t];
        }
        full = all == kAllSectors ? 1u : 0u;
        return full == 0;
      };
      if (thin) {
        thin->ForEachRunInBoxSpread(p, pre_r, [&](const spatial::Grid::Run& run) {
          return witness(thin->order()[run.begin]);
        });
        if (full) continue;
      }
      grid.ForEachInBox(p, pre_r, witness);
      if (full) continue;  // every circle covered: interior
      wide = true;
      if (thin) {
        thin->ForEachRunInBox(
            p, a, [&](const spatial::Grid::Run& run) { return witness(thin->order()[run.begin]); });
      } else {
        grid.ForEachInBox(p, a, witness);
      }
      if (full) continue;
      ++local_tested;
      // Exact, in two steps. Q1, the points of Q in the box of half-edge alpha (3D distance
      // <= 2 alpha), block the widest intervals: their free arcs are often empty already. The
      // rest of Q (3D distance <= rho + alpha) is then subtracted from the arcs that remain,
      // skipping points too far from an arc to block any of it. On a dense cloud the thinned
      // samples of the box come first: the intervals of a subset covering a circle of centres,
      // so do all of Q's (covered[t]); only a circle they leave open is tested with all.
      bool covered[3] = {mask[0] == kAllSectors, mask[1] == kAllSectors, mask[2] == kAllSectors};
      auto add_q1 = [&](int j) {  // Q1: in the box of half-edge alpha, on p's surface
        if (static_cast<std::size_t>(j) == i) return true;
        const Vec3 d = P[j] - p;
        if (!in_box(d) || !same(N[i], d)) return true;
        const Vec2 q(u.dot(d), v.dot(d));
        if (q.squaredNorm() > internal::kCoincident2) Q1.push_back(q);
        return true;
      };
      if (thin) {
        Q1.clear();
        thin->ForEachRunInBox(
            p, a, [&](const spatial::Grid::Run& run) { return add_q1(thin->order()[run.begin]); });
        bool all = true;
        for (std::size_t t = 0; t < m; ++t) {
          if (covered[t]) continue;
          FreeArcs(Q1, a, rhos[t], &iv, &thin_arcs[t]);
          covered[t] = thin_arcs[t].empty();
          all = all && covered[t];
        }
        if (all) continue;  // interior
      }
      Q1.clear();
      grid.ForEachInBox(p, a, add_q1);
      bool found = false;
      bool have_far = false;
      std::size_t t = 0;
      for (; t < m && !found; ++t) {
        if (covered[t]) continue;
        if (thin) {
          // The thinned samples' free arcs, less every interval of Q1 near them: most of the
          // box lies far from a border point's free arcs, and costs no interval.
          arcs = thin_arcs[t];
          Reach(arcs, a, rhos[t], &near);
          for (std::size_t q = 0; q < Q1.size() && !arcs.empty(); ++q)
            Subtract(Q1[q], a, rhos[t], k[t], &arcs, &tmp, &near);
        } else {
          FreeArcs(Q1, a, rhos[t], &iv, &arcs);
          Reach(arcs, a, rhos[t], &near);
        }
        if (arcs.empty()) continue;
        if (!have_far) {
          Far.clear();
          const double r2 = reach * reach;
          grid.ForEachInBox(p, reach, [&](int j) {
            if (static_cast<std::size_t>(j) == i) return true;
            const Vec3 d = P[j] - p;
            if (d.squaredNorm() > r2 || in_box(d) || !same(N[i], d)) return true;
            const Vec2 q(u.dot(d), v.dot(d));
            if (q.squaredNorm() > internal::kCoincident2) Far.push_back({q, d.squaredNorm()});
            return true;
          });
          have_far = true;
        }
        bool any = !Q1.empty();
        for (std::size_t f = 0; f < Far.size() && !any; ++f)
          any = Far[f].second <= (rhos[t] + a) * (rhos[t] + a);
        if (!any) continue;  // Q empty: no p1, not a boundary point (paper step 4)
        const double member2 = (rhos[t] + a) * (rhos[t] + a);  // Q: 3D distance <= rho + alpha
        for (std::size_t f = 0; f < Far.size() && !arcs.empty(); ++f)
          if (Far[f].second <= member2)
            Subtract(Far[f].first, a, rhos[t], k[t], &arcs, &tmp, &near);
        found = !arcs.empty();
        if (found) break;
      }
      r.boundary[i] = !found ? 0 : t < 2 ? 1 : 2;
    }
    tested += local_tested;
  });
  Finish(&r);
  r.summary.tested = tested.load();
  return r;
}

}  // namespace

Result SweepRollingCircle::Detect(const Points3& P, const Normals3& N,
                                  const Options& options) const {
  return Sweep(P, N, options, false, 0);
}

Result SweepRollingBand::Detect(const Points3& P, const Normals3& N, const Options& options) const {
  if (options.band > 0) return Sweep(P, N, options, true, 0);
  const double h = options.spacing > 0 ? options.spacing : spatial::EstimateSpacing(P);
  if (!(h > 0)) return Sweep(P, N, options, false, 0);
  return Sweep(P, N, options, true, h);
}

}  // namespace castbench::boundary
