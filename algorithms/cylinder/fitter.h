// The cylinder family's method interface (DESIGN.md, "One method family"): fit a cylinder to
// scanned points of one cylindrical surface (the paper's section 2.1, formulas 5-8, Table 2).
//
// Conventions shared by every method:
// - A Cylinder is an infinite axis line (point, unit axis) and a radius, in millimetres. The
//   axis sign is arbitrary; `point` is canonicalised to the axis point closest to the
//   centroid of the input points, so two fits of the same data are directly comparable.
// - Summary::rms is the root-mean-square orthogonal distance | |(x - p) x a| - r | over the
//   points the method used (all points for the least-squares methods, the inliers for the
//   RANSAC and robust methods); Summary::inliers counts those points.
// - Degenerate input (too few points, a plane, a line, all points on the axis) is reported as
//   Termination::kDegenerate, non-finite input or bad options as kInvalidInput; the cylinder
//   is then all zeros, never NaN.
#pragma once

#include <cstdint>
#include <string>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::cylinder {

struct Cylinder {
  Vec3 point = Vec3::Zero();  // a point on the axis
  Vec3 axis = Vec3::Zero();   // unit direction (sign arbitrary)
  double radius = 0;
};

enum class Loss { kNone, kHuber, kCauchy };

struct Options {
  int max_iterations = 100;         // iterations of the iterative refinements
  double tolerance = 1e-12;         // relative step / cost tolerance of the refinements
  std::uint64_t seed = 0;           // randomised steps (subsamples, RANSAC) derive from this
  int normals_k = 16;               // neighbours of the normal estimate (when N is null)
  std::string normals = "pca_knn";  // the normals method (algorithms/normals) when N is null
  // RANSAC (pcl_ransac, cgal_ransac): inlier band half-width in mm, and the radius range.
  double inlier_threshold = 0.25;
  double min_radius = 0.5, max_radius = 5000;
  int ransac_iterations = 2000;
  // ceres_lm: an optional robust loss with its scale (mm); kNone = plain least squares.
  Loss loss = Loss::kNone;
  double loss_scale = 0.1;
  // robust_least_squares: points with |residual| > mad_cutoff * 1.4826 * MAD are outliers.
  double mad_cutoff = 3.5;
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  int iterations = -1;
  double rms = -1;
  long long inliers = -1;
  double seconds = 0;
};

struct Result {
  Cylinder cylinder;  // valid iff IsUsable(summary.termination)
  Summary summary;
};

class Fitter {
 public:
  virtual ~Fitter() = default;
  // const and thread-safe. N (unit normals, one per point) may be null; methods that need
  // normals then estimate them (algorithms/normals).
  [[nodiscard]] virtual Result Fit(const Points3& P, const Normals3* N,
                                   const Options& options) const = 0;
};

const Registry<Fitter>& Fitters();

// The method the CLI and the reports use when none is named.
inline constexpr const char* kDefaultMethod = "robust_least_squares";

// --- helpers shared by the methods and the evaluation -------------------------------------

// Orthogonal distance residual |(x - p) x a| - r (a unit).
double Residual(const Cylinder& c, const Vec3& x);
// Root-mean-square residual over P.
double Rms(const Cylinder& c, const Points3& P);
// Moves c.point to the axis point closest to `reference`, normalises the axis.
Cylinder Canonical(Cylinder c, const Vec3& reference);
Vec3 Centroid(const Points3& P);
// Angle between two axis directions in radians, sign-free: in [0, pi/2].
double AxisAngle(const Vec3& a, const Vec3& b);
// Distance from x to the axis line of c.
double DistanceToAxis(const Cylinder& c, const Vec3& x);

// The first-order (Gauss-Newton, Cramer-Rao at the truth) bound of a cylinder fitted to points
// on `c` with independent residuals of standard deviation `sigma` along the surface normal.
// Parameters: the axis point at the points' centroid moved across the axis (two, along e1 and
// e2 across the axis), the axis tilt toward e1 and e2 (radians), the radius.
struct FitBound {
  Vec3 point = Vec3::Zero();  // the axis point nearest the points' centroid
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  Eigen::Matrix<double, 5, 5> covariance = Eigen::Matrix<double, 5, 5>::Zero();
  double axis_point_sd_mm = 0;  // sqrt(C00 + C11): the axis point across the axis
  double axis_sd_deg = 0;       // sqrt(C22 + C33): the axis direction
  double radius_sd_mm = 0;
  // The axis point's 3x3 covariance in the points' frame (rank 2: nothing along the axis).
  Eigen::Matrix3d PointCovariance() const;
};
// Zero covariance (and sd) when the points do not fix the five parameters.
FitBound Bound(const Cylinder& c, const Points3& points, double sigma);

// Validates points, normals and options; classifies degenerate point sets (fewer than
// `min_points`, all (nearly) collinear or coplanar). On failure fills *failed and returns false.
bool CheckInput(const Points3& P, const Normals3* N, const Options& options, int min_points,
                Result* failed);

// The normals to use: N if given, else those of the normals method options.normals over
// options.normals_k neighbours (zero where a point has none), kept in *storage.
const Normals3& NormalsOrEstimate(const Points3& P, const Normals3* N, const Options& options,
                                  Normals3* storage);

// Fills the summary of a finished fit: canonical point, rms and inliers over `used`, and a
// final sanity check: a non-finite or non-positive radius becomes kFailed; kDegenerate when
// the points are a plane within their noise (the median absolute residual of the best plane
// through all points is at most 1.2 times the cylinder's), a line within their noise (radius
// at most 5 median residuals), or the radius exceeds options.max_radius.
void Finish(const Points3& P, const Points3& used, const Options& options, Result* r);

}  // namespace castbench::cylinder
