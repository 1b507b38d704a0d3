#include "algorithms/circle/ransac.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/circle/geometric.h"
#include "algorithms/circle/hyper.h"
#include "algorithms/core/msac.h"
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
  const double t = options.ransac_threshold / f.scale;  // in the normalised frame
  Rng rng(DeriveSeed(options.seed, "circle_ransac"));
  const MsacBest<Circle2> best = Msac3<Circle2>(
      f.points, t, options.ransac_max_trials, options.ransac_confidence, rng,
      [&](std::size_t i, std::size_t j, std::size_t k, Circle2* c) {
        return Circumcircle(f.points[i], f.points[j], f.points[k], c);
      },
      [](const Vec2& p, const Circle2& c) { return std::abs((p - c.center).norm() - c.radius); });
  const int trials = best.trials;
  if (best.inliers < 3) {
    Result r = Failure(Termination::kDegenerate,
                       "no sample of 3 points gives a circle with at least 3 inliers");
    r.summary.iterations = trials;
    return r;
  }
  const Circle2 sample = f.ToOriginal(best.model);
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
