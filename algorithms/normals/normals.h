// The normals family (DESIGN.md "One method family"): a unit normal per point of a surface
// sampling, for the boundary test's tangent planes, the cylinder fits and the hole axes.
// Methods (one .h/.cc each, registered in registry.cc):
//   pca_knn                PCA over the k nearest neighbours (Hoppe et al. 1992), MST-oriented
//   pca_cells              PCA over the 3 x 3 x 3 block of grid cells around each point's cell
//                          (one normal per cell; the boundary family's tangent normals)
//   cgal_jet               CGAL::jet_estimate_normals (Cazals & Pouget 2005, osculating jets)
//   cgal_vcm               CGAL::vcm_estimate_normals (Merigot et al. 2011, Voronoi covariance)
//   pcl_normal_estimation  pcl::NormalEstimationOMP (PCA over the k nearest, PCL's solver)
//   crease_aware           ours: per point, the best-fitting of the 27 cell blocks around its
//                          cell that passes through it (offset neighbourhoods): a face point
//                          next to an edge does not mix in the wall; per cell, threads
//   crease_aware_knn       ours: the same selection over the k-NN neighbourhoods of the point's
//                          neighbours, refit on the point's own neighbours on the chosen plane
//
// Conventions shared by every method (Estimator::Estimate enforces them):
// - Result::normals has one entry per input point, unit length, never NaN. A point whose
//   normal cannot be estimated (non-finite coordinates, a degenerate neighbourhood: too few
//   points, collinear) has valid[i] = 0 and a zero normal.
// - Orientation: toward options.viewpoint when given (a scanner sees the surface from its
//   side); otherwise consistent along the surface by Hoppe's propagation over a minimum
//   spanning tree with weights 1 - |n_i . n_j| (pca_knn: over the k-neighbour graph; the
//   others: over the grid cells of pca_cells, each point then agreeing with its cell), then
//   each connected part flipped so that most normals point away from the cloud's centroid
//   (outward on a convex part such as the outer face of a cylinder).
// - Non-finite points are skipped (invalid) and take part in no neighbourhood.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::spatial {
class Grid;
}

namespace castbench::normals {

struct Options {
  int k = 16;                     // neighbours including the point itself (k-NN methods); >= 3
  std::optional<Vec3> viewpoint;  // orient toward it if set
  int threads = 0;                // 0: hardware concurrency; results do not depend on it
  double cell = 0;                // pca_cells and the orientation cells: edge, mm (0: 3 x spacing)
  // pca_cells: a spatial::Grid of the very points given, with edge `cell`, that the caller has
  // built anyway (the hole pipeline's 3 h grid); used instead of building one. Not owned.
  const spatial::Grid* cells_grid = nullptr;
  // cgal_jet: degree of the fitted jet (2: osculating quadric).
  int jet_degree = 2;
  // cgal_vcm: offset radius (the Voronoi cells are clipped by a ball of this radius) and the
  // convolution radius, in point spacings (CGAL's advice: the offset radius about the local
  // feature size, the convolution radius about the noise; both derived from the spacing here).
  double vcm_offset_spacings = 4, vcm_convolve_spacings = 2;
  // cgal_vcm builds a 3D Delaunay triangulation of the whole cloud: refused above this size.
  std::size_t vcm_max_points = 1500000;
  // crease_aware: a neighbour q is on the chosen plane if its distance to it is at most
  // crease_sigmas x the plane's RMS residual + crease_band x the neighbourhood's RMS radius.
  double crease_sigmas = 3, crease_band = 0.05;
  // crease_aware: cell edge in point spacings (when cell is 0).
  double crease_cell_spacings = 2;
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  std::size_t valid = 0, invalid = 0;  // points with / without a normal
  std::size_t non_finite = 0;          // of the invalid: non-finite input points
  double spacing = 0;                  // estimated point spacing (mm), where a method used it
  double seconds = 0;
};

struct Result {
  Normals3 normals;                 // one per point: unit, or zero where valid[i] == 0
  std::vector<std::uint8_t> valid;  // one per point: 1 = estimated
  std::vector<double> curvature;    // surface variation lambda_0 / sum, where the method has one
                                    // (else empty)
  Summary summary;
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  // const and thread-safe; never throws. Checks the options (kInvalidInput), skips non-finite
  // points, runs the method on the finite ones (fewer than 3: kDegenerate, every point
  // invalid), orients and fills the summary (kFeasible when at least one normal was found,
  // else kDegenerate).
  [[nodiscard]] Result Estimate(const Points3& points, const Options& options = {}) const;

 protected:
  // `points`: finite, at least 3. Fills r->normals and r->valid (one per point; any sign) and
  // optionally r->curvature and r->summary.spacing; returns kFeasible or a failure.
  virtual Termination Compute(const Points3& points, const Options& options, Result* r) const = 0;
  // True if Compute orients the normals itself (by the family's convention).
  virtual bool OrientsItself() const { return false; }
};

const Registry<Estimator>& Estimators();

// The method used when none is named: the hole pipeline's tangent normals (pca_cells) and
// the cylinder fits' (pca_knn), unchanged from before the family existed.
inline constexpr const char* kDefaultHoles = "pca_cells";
inline constexpr const char* kDefaultCylinder = "pca_knn";

// Orients `normals` in place by the family's convention (see above): toward the viewpoint if
// given, else by propagation over the grid cells of edge `cell` (0: 3 x spacing). Points with
// valid[i] == 0 are left alone.
void Orient(const Points3& points, const std::vector<std::uint8_t>& valid,
            const std::optional<Vec3>& viewpoint, double cell, int threads, Normals3* normals);

// --- kept for the callers that predate the family -------------------------------------------

struct Estimate {
  Normals3 normals;               // unit normals; zero for points with a degenerate neighbourhood
  std::vector<double> curvature;  // surface variation lambda_min / (sum of lambdas)
};

// pca_knn without the checks: throws std::invalid_argument for k < 3; fewer than 3 points give
// zero normals. Finite points expected.
Estimate EstimateNormals(const Points3& P, const Options& options = {});
// The same from the k - 1 nearest neighbours the caller has found: nbr[i * stride + j] for
// j < stride, nearest first, excluding i (-1 ends a short list). The same neighbourhoods give
// the same normals as EstimateNormals up to rounding (the sums run in another order). Throws
// std::invalid_argument when stride < k - 1 or nbr is not stride per point.
Estimate EstimateNormalsFromNeighbours(const Points3& P, const std::vector<int>& nbr, int stride,
                                       const Options& options = {});

// pca_cells' normals with its own sign rule: toward `viewpoint` if given, else the largest
// component positive (not consistent across a curved surface; the boundary test does not
// care). Zero for a degenerate block. Multi-threaded, deterministic.
Normals3 CellNormals(const Points3& points, double cell = 0, int threads = 0,
                     std::optional<Vec3> viewpoint = std::nullopt);

// Angle in degrees between unit vectors a and b; with `signless`, between the lines.
double AngleDeg(const Vec3& a, const Vec3& b, bool signless = false);

}  // namespace castbench::normals
