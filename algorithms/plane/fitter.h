// The plane family's method interface (DESIGN.md, "One method family"): a plane through a
// point cloud, as a point on it and a unit normal.
#pragma once

#include <cstdint>
#include <string>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::plane {

struct Plane {
  Vec3 point = Vec3::Zero();    // a point on the plane (the centroid of the points fitted)
  Vec3 normal = Vec3::UnitZ();  // unit normal; its sign is fixed by SignConvention()

  double SignedDistance(const Vec3& p) const { return normal.dot(p - point); }
};

struct Options {
  std::uint64_t seed = 0;            // ransac draws from Rng(DeriveSeed(seed, "plane_ransac"))
  double ransac_threshold = 0.1;     // mm: a point within this distance of a plane is an inlier
  int ransac_max_trials = 1000;      // cap on minimal samples
  double ransac_confidence = 0.999;  // adaptive stop: P(at least one all-inlier sample)
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  int iterations = -1;  // ransac: trials drawn
  int inliers = -1;     // points used in the final fit
  double rms = -1;      // root mean square orthogonal distance over the points fitted (mm)
};

struct Result {
  Plane plane;  // valid iff IsUsable(summary.termination)
  Summary summary;
};

class Fitter {
 public:
  virtual ~Fitter() = default;
  // const and thread-safe; never throws, reports failure in the summary.
  [[nodiscard]] virtual Result Fit(const Points3& points, const Options& options) const = 0;
};

const Registry<Fitter>& Fitters();

// Orientation rule shared by every method, so results compare without sign juggling: the
// normal's largest-magnitude component is positive (the first one on ties).
Vec3 SignConvention(const Vec3& normal);

// Checks options and points (at least 3, all finite); on failure fills `failed`.
bool CheckInput(const Points3& points, const Options& options, Result* failed);

// Root mean square orthogonal distance of `points` to `plane`.
double RmsDistance(const Points3& points, const Plane& plane);

}  // namespace castbench::plane
