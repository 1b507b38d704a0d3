#include <algorithm>
#include <atomic>
#include <cmath>

#include "algorithms/boundary/local_frame.h"
#include "algorithms/boundary/methods.h"
#include "algorithms/spatial/grid.h"
#include "algorithms/spatial/parallel.h"

namespace castbench::boundary {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// Octant (0..7) of the direction (x, y); ties go either way, which the prefilter allows.
inline int Octant(double x, double y) {
  if (y >= 0) {
    if (x >= 0) return y < x ? 0 : 1;
    return -x < y ? 2 : 3;
  }
  if (x < 0) return -y < -x ? 4 : 5;
  return -y > x ? 6 : 7;
}

// Centres at distance rho >= alpha from p: c(theta) = p + rho (cos theta, sin theta). A
// neighbour q at distance d, angle phi, lies within alpha of c(theta) iff
// cos(theta - phi) >= (rho^2 + d^2 - alpha^2) / (2 rho d): the closed interval
// [phi - w, phi + w], w = acos of that (rho = alpha: acos(d / 2 alpha)). Returns
// true if the intervals leave a gap on the circle of centres (an empty disc exists).
bool HasGap(const std::vector<Vec2>& Q, double alpha, double rho,
            std::vector<std::pair<double, double>>* iv) {
  if (Q.empty()) return false;  // no p1: not a boundary point (paper step 4)
  iv->clear();
  const double k = rho * rho - alpha * alpha;
  for (const Vec2& q : Q) {
    const double d2 = q.squaredNorm();
    const double d = std::sqrt(d2);
    double c;
    if (k == 0) {
      c = std::min(1.0, d / (2 * alpha));
    } else {
      c = (k + d2) / (2 * rho * d);
      if (c > 1) continue;  // q too near p or too far to touch any of these discs
    }
    const double w = std::acos(c);
    double phi = std::atan2(q.y(), q.x());
    double a = phi - w;
    if (a < 0) a += kTwoPi;
    if (a < 0) a += kTwoPi;
    iv->emplace_back(a, a + 2 * w);
  }
  if (iv->empty()) return true;
  std::sort(iv->begin(), iv->end());
  const double a0 = (*iv)[0].first;
  double cur = (*iv)[0].second;
  for (const auto& [a, b] : *iv)  // wrapped parts cover [a0, b - 2 pi]
    if (b - kTwoPi > cur) cur = b - kTwoPi;
  for (std::size_t j = 1; j < iv->size(); ++j) {
    if ((*iv)[j].first > cur) return true;
    cur = std::max(cur, (*iv)[j].second);
  }
  return cur < a0 + kTwoPi;
}

// The sweep over every point for the circles of centres at distances `rhos` (each >= alpha):
// a point is marked if any of them leaves a gap.
Result Sweep(const Points3& P, const Normals3& N, const Options& options,
             const std::vector<double>& rhos) {
  Result r;
  if (!CheckInput(P, N, options, &r)) return r;
  r.boundary.assign(P.size(), 0);
  const double a = options.alpha;
  const double reach = rhos.back() + a;  // farthest neighbour that can block (3D)
  const double pre_r = a / 2;            // prefilter box: every point in it is within 0.87 alpha
  const spatial::Grid grid(P, a / 2);
  const std::size_t m = std::min<std::size_t>(rhos.size(), 2);
  std::vector<double> k(m);
  for (std::size_t t = 0; t < m; ++t) k[t] = rhos[t] * rhos[t] - a * a;
  std::atomic<std::size_t> tested{0};
  spatial::ParallelFor(P.size(), options.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<Vec2> Q, Q1;
    std::vector<std::pair<double, double>> iv;
    std::size_t local_tested = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      if (N[i].squaredNorm() == 0) continue;
      Vec3 u, v;
      internal::Basis(N[i], &u, &v);
      const Vec3& p = P[i];
      // Prefilter, per circle of centres: a neighbour with w > 45 degrees in each of the 8
      // octants covers it. w > 45 degrees iff rho^2 - alpha^2 + s^2 < sqrt(2) rho s (s the
      // projected distance; for rho = alpha, s < sqrt(2) alpha).
      unsigned mask[2] = {0, 0};
      unsigned full = 0;
      grid.ForEachInBox(p, pre_r, [&](int j) {
        const Vec3 d = P[j] - p;
        const double x = u.dot(d), y = v.dot(d);
        const double s2 = x * x + y * y;
        if (s2 <= internal::kCoincident2 || d.squaredNorm() > 0.75 * a * a) return true;
        const double s = std::sqrt(s2);
        const unsigned bit = 1u << Octant(x, y);
        full = 1;
        for (std::size_t t = 0; t < m; ++t) {
          if (k[t] + s2 < 1.4142135623730951 * rhos[t] * s) mask[t] |= bit;
          full &= mask[t] == 0xFFu ? 1u : 0u;
        }
        return full == 0;
      });
      if (full) continue;  // every circle covered: interior
      ++local_tested;
      // Cascade, exact: the points of Q near p (the cells overlapping the box of half-edge
      // alpha) often cover the circle already, and a covering subset of Q means Q covers it.
      // The cells reach beyond the box, so membership of Q (3D distance <= rho + alpha) is
      // tested.
      Q1.clear();
      grid.ForEachInBox(p, a, [&](int j) {
        if (static_cast<std::size_t>(j) == i) return true;
        const Vec3 d = P[j] - p;
        if (d.squaredNorm() > 4 * a * a) return true;
        const Vec2 q(u.dot(d), v.dot(d));
        if (q.squaredNorm() > internal::kCoincident2) Q1.push_back(q);
        return true;
      });
      bool found = false;
      bool have_q = false;
      for (std::size_t t = 0; t < m && !found; ++t) {
        if (mask[t] == 0xFFu) continue;
        if (!Q1.empty() && !HasGap(Q1, a, rhos[t], &iv)) continue;
        if (!have_q) {
          internal::ProjectedNeighbourhood(grid, P, static_cast<int>(i), u, v, reach, &Q);
          have_q = true;
        }
        found = HasGap(Q, a, rhos[t], &iv);
      }
      r.boundary[i] = found ? 1 : 0;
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
  return Sweep(P, N, options, {options.alpha});
}

Result SweepRollingBand::Detect(const Points3& P, const Normals3& N, const Options& options) const {
  double band = options.band;
  if (!(band > 0)) band = options.band_spacings * spatial::EstimateSpacing(P);
  if (!(band > 0)) return Sweep(P, N, options, {options.alpha});
  return Sweep(P, N, options, {options.alpha, options.alpha + band});
}

}  // namespace castbench::boundary
