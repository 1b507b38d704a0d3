#include "algorithms/cylinder/robust_least_squares.h"

#include <algorithm>
#include <cmath>

#include "algorithms/core/timer.h"
#include "algorithms/cylinder/least_squares.h"

namespace castbench::cylinder {

namespace {

double Median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

Result RobustLeastSquares::Fit(const Points3& P, const Normals3* N,
                               const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Cylinder c;
  if (!RobustStart(P, options.seed, &c)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "no projection direction gives a circle";
    return r;
  }
  // Below kMinForRejection points the residual scale from the median is unreliable (a
  // five-parameter fit absorbs much of the residuals of a few points): plain least squares.
  constexpr std::size_t kMinForRejection = 100;
  std::vector<int> inliers, previous;
  std::vector<double> res(P.size()), dev(P.size());
  RefineReport rep;
  int iterations = 0;
  for (int round = 0; round < 6; ++round) {
    for (std::size_t i = 0; i < P.size(); ++i) res[i] = Residual(c, P[i]);
    const double med = Median(res);
    for (std::size_t i = 0; i < P.size(); ++i) dev[i] = std::fabs(res[i] - med);
    const double sigma = 1.4826 * Median(dev);
    const double cut = std::max(options.mad_cutoff * sigma, 1e-9 * (1 + c.radius));
    inliers.clear();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (dev[i] <= cut || P.size() < kMinForRejection) inliers.push_back(static_cast<int>(i));
    if (inliers.size() < 6) {
      r.summary.termination = Termination::kDegenerate;
      r.summary.message = "fewer than 6 inliers";
      return r;
    }
    if (round > 0 && inliers == previous) break;
    rep = RefineLeastSquares(P, &inliers, options, &c);
    iterations += rep.iterations;
    previous.swap(inliers);
  }
  // `previous` holds the inlier set of the last refinement.
  Points3 used;
  used.reserve(previous.size());
  for (int i : previous) used.push_back(P[i]);
  r.cylinder = c;
  r.summary.termination = rep.termination;
  r.summary.iterations = iterations;
  Finish(P, used, options, &r);
  r.summary.seconds = watch.Seconds();
  return r;
}

}  // namespace castbench::cylinder
