// The circle family's method interface (DESIGN.md, "One method family"): circles fitted to
// 2D points, and (fit3d.h) to 3D points near a plane.
#pragma once

#include <cstdint>
#include <string>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::circle {

struct Circle2 {
  Vec2 center = Vec2::Zero();
  double radius = 0;
};

struct Options {
  int max_iterations = 100;          // geometric: Levenberg-Marquardt iterations
  double tolerance = 1e-12;          // geometric: relative cost / step tolerance
  std::uint64_t seed = 0;            // ransac draws from Rng(DeriveSeed(seed, "circle_ransac"))
  double ransac_threshold = 0.1;     // mm: a point this close to a circle is an inlier
  int ransac_max_trials = 1000;      // cap on minimal samples
  double ransac_confidence = 0.999;  // adaptive stop: P(at least one all-inlier sample)
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  int iterations = -1;  // geometric: LM iterations; ransac: trials; algebraic: Newton/0
  int inliers = -1;     // points used in the final fit
  double rms = -1;      // root mean square orthogonal distance to the circle (mm)
};

struct Result {
  Circle2 circle;  // valid iff IsUsable(summary.termination)
  Summary summary;
};

class Fitter {
 public:
  virtual ~Fitter() = default;
  // const and thread-safe; never throws, reports failure in the summary.
  [[nodiscard]] virtual Result Fit(const Points2& points, const Options& options) const = 0;
};

const Registry<Fitter>& Fitters();

// The points moved to their centroid and divided by their rms distance from it: the frame
// every algebraic fit works in, so large offsets and scales cost no precision.
struct Normalized {
  Points2 points;
  Vec2 centroid = Vec2::Zero();
  double scale = 1;  // rms distance from the centroid
  Circle2 ToOriginal(const Circle2& c) const {
    return {centroid + scale * c.center, scale * c.radius};
  }
};

// Checks options and points: kInvalidInput for bad options or NaN/infinite coordinates;
// kDegenerate for fewer than 3 points, identical points, or collinear points. On success
// fills `normalized`; on failure fills `failed`.
bool CheckInput(const Points2& points, const Options& options, Normalized* normalized,
                Result* failed);

// A result from an algebraic circle (A (x²+y²) + B x + C y + D = 0, in the normalised frame):
// kDegenerate if it is a line (A = 0 to working precision), else the circle in the original
// frame with its rms.
Result FromAlgebraic(const Eigen::Vector4d& abcd, const Normalized& frame, const Points2& original,
                     int iterations);

double RmsDistance(const Points2& points, const Circle2& circle);

// A Result carrying only a failure.
Result Failure(Termination t, std::string message);

}  // namespace castbench::circle
