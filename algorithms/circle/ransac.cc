#include "algorithms/circle/ransac.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/circle/geometric.h"
#include "algorithms/circle/hyper.h"
#include "algorithms/core/rng.h"

namespace castbench::circle {

bool Circumcircle(const Vec2& p, const Vec2& q, const Vec2& r, Circle2* out) {
  const Vec2 b = q - p, c = r - p;
  const double d = 2 * (b.x() * c.y() - b.y() * c.x());
  const double scale = b.squaredNorm() + c.squaredNorm();
  if (!(std::abs(d) > 1e-9 * scale)) return false;
  const double b2 = b.squaredNorm(), c2 = c.squaredNorm();
  const Vec2 u((c.y() * b2 - b.y() * c2) / d, (b.x() * c2 - c.x() * b2) / d);
  out->center = p + u;
  out->radius = u.norm();
  return true;
}

namespace {

std::vector<int> Inliers(const Points2& pts, const Circle2& c, double t) {
  std::vector<int> in;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs((pts[i] - c.center).norm() - c.radius) <= t) in.push_back(static_cast<int>(i));
  }
  return in;
}

Points2 Subset(const Points2& pts, const std::vector<int>& idx) {
  Points2 s;
  s.reserve(idx.size());
  for (int i : idx) s.push_back(pts[static_cast<std::size_t>(i)]);
  return s;
}

// Geometric fit of the inliers, started from their hyper fit (or `fallback` if that fails).
Result Refit(const Points2& inliers, const Circle2& fallback, const Options& options) {
  const Result start = HyperFit(inliers, options);
  return GeometricFrom(inliers, IsUsable(start.summary.termination) ? start.circle : fallback,
                       options);
}

}  // namespace

Result Ransac::Fit(const Points2& points, const Options& options) const {
  Normalized f;
  Result failed;
  if (!CheckInput(points, options, &f, &failed)) return failed;
  const std::size_t n = f.points.size();
  const double t = options.ransac_threshold / f.scale;  // in the normalised frame
  Rng rng(DeriveSeed(options.seed, "circle_ransac"));
  int best_count = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  Circle2 best;
  long needed = options.ransac_max_trials;
  int trials = 0;
  for (; trials < needed; ++trials) {
    const std::size_t i = rng.Below(n);
    std::size_t j = rng.Below(n - 1);
    if (j >= i) ++j;
    std::size_t k = rng.Below(n - 2);
    if (k >= std::min(i, j)) ++k;
    if (k >= std::max(i, j)) ++k;
    Circle2 cand;
    if (!Circumcircle(f.points[i], f.points[j], f.points[k], &cand)) continue;
    int count = 0;
    double cost = 0;
    for (const auto& p : f.points) {
      const double d = std::abs((p - cand.center).norm() - cand.radius);
      if (d <= t) {
        ++count;
        cost += d * d;
      } else {
        cost += t * t;
      }
    }
    if (count > best_count || (count == best_count && cost < best_cost)) {
      best_count = count;
      best_cost = cost;
      best = cand;
      const double w = static_cast<double>(count) / static_cast<double>(n);
      const double all_in = w * w * w;
      if (all_in >= 1.0) {
        needed = trials + 1;
      } else if (all_in > 0) {
        const double m = std::log(1 - options.ransac_confidence) / std::log1p(-all_in);
        needed = std::min<long>(options.ransac_max_trials, static_cast<long>(std::ceil(m)));
      }
    }
  }
  if (best_count < 3) {
    Result r = Failure(Termination::kDegenerate,
                       "no sample of 3 points gives a circle with at least 3 inliers");
    r.summary.iterations = trials;
    return r;
  }
  const Circle2 sample = f.ToOriginal(best);
  std::vector<int> in = Inliers(points, sample, options.ransac_threshold);
  Result r = Refit(Subset(points, in), sample, options);
  if (IsUsable(r.summary.termination)) {
    const std::vector<int> again = Inliers(points, r.circle, options.ransac_threshold);
    if (again.size() >= 3 && again != in) {
      const Result r2 = Refit(Subset(points, again), r.circle, options);
      if (IsUsable(r2.summary.termination)) {
        r = r2;
        in = again;
      }
    }
  }
  r.summary.iterations = trials;
  if (IsUsable(r.summary.termination)) {
    r.summary.termination = Termination::kFeasible;
    r.summary.inliers = static_cast<int>(in.size());
  }
  return r;
}

}  // namespace castbench::circle
