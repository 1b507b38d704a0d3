#include "algorithms/plane/ransac.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/core/msac.h"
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

  const double t = options.ransac_threshold;
  Rng rng(DeriveSeed(options.seed, "plane_ransac"));
  const MsacBest<Plane> best = Msac3<Plane>(
      points, t, options.ransac_max_trials, options.ransac_confidence, rng,
      [&](std::size_t i, std::size_t j, std::size_t k, Plane* pl) {
        const Vec3 e1 = points[j] - points[i], e2 = points[k] - points[i];
        const Vec3 cr = e1.cross(e2);
        const double scale = e1.squaredNorm() + e2.squaredNorm();
        if (!(cr.norm() > 1e-9 * scale)) return false;  // (nearly) collinear triple
        *pl = Plane{points[i], cr.normalized()};
        return true;
      },
      [](const Vec3& p, const Plane& pl) { return std::abs(pl.SignedDistance(p)); });
  const int trials = best.trials;
  if (best.inliers < 3) {
    Result r;
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "no sample of 3 points spans a plane with at least 3 inliers";
    r.summary.iterations = trials;
    return r;
  }
  std::vector<int> in = Inliers(points, best.model, t);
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
