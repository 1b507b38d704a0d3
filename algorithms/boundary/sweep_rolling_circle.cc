#include <algorithm>
#include <atomic>
#include <cmath>

#include "algorithms/boundary/local_frame.h"
#include "algorithms/boundary/methods.h"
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

// True if the closed intervals [phi - w, phi + w] of the neighbours leave a gap on the circle.
bool HasGap(const std::vector<Vec2>& Q, double alpha, std::vector<std::pair<double, double>>* iv) {
  if (Q.empty()) return false;  // no p1: not a boundary point (paper step 4)
  iv->clear();
  for (const Vec2& q : Q) {
    const double d = q.norm();
    const double c = std::min(1.0, d / (2 * alpha));
    const double w = std::acos(c);
    double phi = std::atan2(q.y(), q.x());
    double a = phi - w;
    if (a < 0) a += kTwoPi;
    if (a < 0) a += kTwoPi;
    iv->emplace_back(a, a + 2 * w);
  }
  std::sort(iv->begin(), iv->end());
  const double a0 = (*iv)[0].first;
  double cur = (*iv)[0].second;
  for (const auto& [a, b] : *iv)  // wrapped parts cover [a0, b - 2 pi]
    if (b - kTwoPi > cur) cur = b - kTwoPi;
  for (std::size_t k = 1; k < iv->size(); ++k) {
    if ((*iv)[k].first > cur) return true;
    cur = std::max(cur, (*iv)[k].second);
  }
  return cur < a0 + kTwoPi;
}

}  // namespace

Result SweepRollingCircle::Detect(const Points3& P, const Normals3& N,
                                  const Options& options) const {
  Result r;
  if (!CheckInput(P, N, options, &r)) return r;
  r.boundary.assign(P.size(), 0);
  const double a = options.alpha;
  const double pre_r = a / 2;  // prefilter box: every point in it is within 0.87 alpha
  const spatial::Grid grid(P, a / 2);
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
      unsigned mask = 0;
      grid.ForEachInBox(p, pre_r, [&](int j) {
        const Vec3 d = P[j] - p;
        const double x = u.dot(d), y = v.dot(d);
        const double s2 = x * x + y * y;
        // In the box: |d| <= sqrt(3) alpha / 2 < sqrt(2) alpha, so w > 45 degrees.
        if (s2 > internal::kCoincident2 && d.squaredNorm() <= 0.75 * a * a)
          mask |= 1u << Octant(x, y);
        return mask != 0xFFu;
      });
      if (mask == 0xFFu) continue;  // covered: interior
      ++local_tested;
      // Cascade, exact: the points of Q near p (the cells overlapping the box of half-edge
      // alpha, with wide intervals) often cover the circle already, and a covering subset of Q
      // means Q covers it. The cells reach beyond the box, so membership of Q (3D distance
      // <= 2 alpha) is tested.
      Q1.clear();
      grid.ForEachInBox(p, a, [&](int j) {
        if (static_cast<std::size_t>(j) == i) return true;
        const Vec3 d = P[j] - p;
        if (d.squaredNorm() > 4 * a * a) return true;
        const Vec2 q(u.dot(d), v.dot(d));
        if (q.squaredNorm() > internal::kCoincident2) Q1.push_back(q);
        return true;
      });
      if (!Q1.empty() && !HasGap(Q1, a, &iv)) continue;
      internal::ProjectedNeighbourhood(grid, P, static_cast<int>(i), u, v, a, &Q);
      r.boundary[i] = HasGap(Q, a, &iv) ? 1 : 0;
    }
    tested += local_tested;
  });
  Finish(&r);
  r.summary.tested = tested.load();
  return r;
}

}  // namespace castbench::boundary
