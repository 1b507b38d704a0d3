#include "algorithms/plane/ransac.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/core/rng.h"
#include "algorithms/plane/least_squares.h"

namespace castbench::plane {

namespace {

std::vector<int> Inliers(const Points3& points, const Plane& plane, double threshold) {
  std::vector<int> in;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::abs(plane.SignedDistance(points[i])) <= threshold) in.push_back(static_cast<int>(i));
  }
  return in;
}

}  // namespace

Result Ransac::Fit(const Points3& points, const Options& options) const {
  Result failed;
  if (!CheckInput(points, options, &failed)) return failed;
  // A reference scale: triples spanning less area than this are treated as collinear.
  const Result ls = FitLeastSquaresPlane(points);
  if (!IsUsable(ls.summary.termination)) return ls;

  const std::size_t n = points.size();
  const double t = options.ransac_threshold;
  Rng rng(DeriveSeed(options.seed, "plane_ransac"));
  int best_count = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  Plane best;
  long needed = options.ransac_max_trials;
  int trials = 0;
  for (; trials < needed && trials < options.ransac_max_trials; ++trials) {
    const std::size_t i = rng.Below(n);
    std::size_t j = rng.Below(n - 1);
    if (j >= i) ++j;
    std::size_t k = rng.Below(n - 2);
    if (k >= std::min(i, j)) ++k;
    if (k >= std::max(i, j)) ++k;
    const Vec3 e1 = points[j] - points[i], e2 = points[k] - points[i];
    const Vec3 cr = e1.cross(e2);
    const double scale = e1.squaredNorm() + e2.squaredNorm();
    if (!(cr.norm() > 1e-9 * scale)) continue;  // (nearly) collinear triple
    Plane cand{points[i], cr.normalized()};
    int count = 0;
    double cost = 0;
    for (const auto& p : points) {
      const double d = std::abs(cand.SignedDistance(p));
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
    Result r;
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "no sample of 3 points spans a plane with at least 3 inliers";
    r.summary.iterations = trials;
    return r;
  }
  std::vector<int> in = Inliers(points, best, t);
  Result r = FitLeastSquaresPlane(points, &in);
  if (IsUsable(r.summary.termination)) {
    std::vector<int> again = Inliers(points, r.plane, t);
    if (again.size() >= 3 && again != in) {
      Result r2 = FitLeastSquaresPlane(points, &again);
      if (IsUsable(r2.summary.termination)) r = r2;
    }
  }
  r.summary.iterations = trials;
  if (IsUsable(r.summary.termination)) r.summary.termination = Termination::kFeasible;
  return r;
}

}  // namespace castbench::plane
