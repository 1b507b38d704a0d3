#include "algorithms/cylinder/robust_least_squares.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "algorithms/core/rng.h"
#include "algorithms/core/timer.h"
#include "algorithms/cylinder/least_squares.h"

namespace castbench::cylinder {

namespace {

double Median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Rounds of MAD inlier selection and least squares on P from *c, until the inlier set repeats
// (at most 6). False if fewer than 6 inliers remain.
bool Rounds(const Points3& P, const Options& options, Cylinder* c, RefineReport* rep,
            int* iterations, std::vector<int>* used) {
  // Below kMinForRejection points the residual scale from the median is unreliable (a
  // five-parameter fit absorbs much of the residuals of a few points): plain least squares.
  constexpr std::size_t kMinForRejection = 100;
  std::vector<int> inliers, previous;
  std::vector<double> res(P.size()), dev(P.size());
  for (int round = 0; round < 6; ++round) {
    for (std::size_t i = 0; i < P.size(); ++i) res[i] = Residual(*c, P[i]);
    const double med = Median(res);
    for (std::size_t i = 0; i < P.size(); ++i) dev[i] = std::fabs(res[i] - med);
    const double sigma = 1.4826 * Median(dev);
    const double cut = std::max(options.mad_cutoff * sigma, 1e-9 * (1 + c->radius));
    inliers.clear();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (dev[i] <= cut || P.size() < kMinForRejection) inliers.push_back(static_cast<int>(i));
    if (inliers.size() < 6) return false;
    if (round > 0 && inliers == previous) break;
    *rep = RefineLeastSquares(P, &inliers, options, c);
    *iterations += rep->iterations;
    previous.swap(inliers);
  }
  used->swap(previous);
  return true;
}

}  // namespace

Result RobustLeastSquares::Fit(const Points3& P, const Normals3* N, const Options& options) const {
  Result r;
  Stopwatch watch;
  if (!CheckInput(P, N, options, 6, &r)) return r;
  Cylinder c;
  if (!RobustStart(P, options.seed, &c)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "no projection direction gives a circle";
    return r;
  }
  RefineReport rep;
  int iterations = 0;
  std::vector<int> used_idx;
  // Stage 1 on a seeded subsample of 10,000 points when there are many more, so that the
  // rounds on all points start next to the answer; stage 2 on all points.
  constexpr std::size_t kStage1 = 10000;
  if (P.size() > 2 * kStage1) {
    Rng rng(DeriveSeed(options.seed, "robust_least_squares_stage1"));
    std::vector<int> idx(P.size());
    std::iota(idx.begin(), idx.end(), 0);
    Points3 sub;
    sub.reserve(kStage1);
    for (std::size_t k = 0; k < kStage1; ++k) {
      const std::size_t j = k + static_cast<std::size_t>(rng.Below(P.size() - k));
      std::swap(idx[k], idx[j]);
      sub.push_back(P[idx[k]]);
    }
    if (!Rounds(sub, options, &c, &rep, &iterations, &used_idx)) {
      r.summary.termination = Termination::kDegenerate;
      r.summary.message = "fewer than 6 inliers";
      return r;
    }
  }
  if (!Rounds(P, options, &c, &rep, &iterations, &used_idx)) {
    r.summary.termination = Termination::kDegenerate;
    r.summary.message = "fewer than 6 inliers";
    return r;
  }
  const std::vector<int>& previous = used_idx;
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
