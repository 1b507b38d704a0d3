// The filter family (paper section 2.1, formulas 1-2; DESIGN.md "One method family"): each
// method decides which points of a cloud to keep, as a keep-mask over the input. Every
// method drops non-finite points. Methods:
//   invalid             non-finite coordinates only
//   grid_radius         ours: at least `min_neighbors` other points within `radius_factor`
//                       point spacings (uniform grid, multi-threaded), with a second chance
//                       by local density for the points it drops (density_ratio)
//   paper_radius_count  formulas 1-2 as written: R = 5 sigma_d, D_rmin = 50 (see below)
//   pcl_statistical     pcl::StatisticalOutlierRemoval (mean k-NN distance, mean + m sigma)
//   pcl_radius          pcl::RadiusOutlierRemoval with grid_radius's radius and count
//   voxel_grid          one point per voxel: the one nearest the voxel's centroid
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/core/registry.h"
#include "algorithms/core/termination.h"
#include "algorithms/core/types.h"

namespace castbench::filter {

struct Options {
  int threads = 0;           // 0: hardware concurrency (results do not depend on it)
  double spacing = 0;        // mm; 0: estimated (median nearest-neighbour distance; upper quartile
                             // for grid_radius, see grid_radius.cc)
  double radius_factor = 3;  // grid_radius, pcl_radius: R = factor x spacing
  int min_neighbors = 6;     // grid_radius, pcl_radius
  // grid_radius, a second chance for the points the count drops: kept if the distance to
  // their min_neighbors-th nearest neighbour (searched within max_radius_factor x R) is at
  // most density_ratio x the median of that distance at those neighbours. A surface sampled
  // more sparsely than the cloud's spacing says (a steep view spreads a lattice's rows; a
  // far part of the image) keeps its points; an outlier off the surface has a distance of
  // about its offset, its neighbours on the surface a small one. 2: a point at a face's
  // convex corner has about twice the distance of the face inside (a quarter of the disc).
  // 0: off (the count alone, as pcl_radius).
  double density_ratio = 2;
  double max_radius_factor = 4;
  int paper_min_count = 50;       // paper_radius_count: D_rmin
  double paper_sigma_factor = 5;  // paper_radius_count: R = factor x sigma_d
  int sor_k = 50;                 // pcl_statistical: neighbours (PCL tutorial value)
  double sor_stddev = 1.0;        // pcl_statistical: multiplier (PCL tutorial value)
  double voxel = 0;               // voxel_grid leaf, mm; 0: 2 x spacing
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  std::size_t kept = 0, removed = 0;
  std::size_t rescued = 0;  // grid_radius: kept by the second chance (density_ratio)
  double spacing = -1;      // spacing used (mm)
  double radius = -1;       // search radius used (mm), radius methods
  double sigma_d = -1;      // paper_radius_count: the sigma_d of formula 2
};

struct Result {
  std::vector<std::uint8_t> keep;  // one per input point; valid iff IsUsable(termination)
  Summary summary;
};

class Filter {
 public:
  virtual ~Filter() = default;
  // const and thread-safe; never throws, reports failure in the summary.
  [[nodiscard]] virtual Result Apply(const Points3& points, const Options& options) const = 0;
};

const Registry<Filter>& Filters();

// Shared helpers.
// Checks options; on failure fills `failed` (kInvalidInput). Empty input: kDegenerate.
bool CheckInput(const Points3& points, const Options& options, Result* failed);
// Fills kept/removed and termination kFeasible.
void Finish(Result* r);
// The finite-point mask.
std::vector<std::uint8_t> FiniteMask(const Points3& points);

// Against the generator's labels: label -1 = outlier, artefact or background.
struct Metrics {
  double outliers_removed = -1;  // fraction of label -1 points removed
  double inliers_kept = -1;      // fraction of label >= 0 points kept
  double boundary_kept = -1;     // fraction of boundary-labelled points kept
};
Metrics Evaluate(const std::vector<std::uint8_t>& keep, const std::vector<int>& surface,
                 const std::vector<int>& boundary);

// Points with keep != 0, and the index map (kept -> input).
Points3 Select(const Points3& points, const std::vector<std::uint8_t>& keep,
               std::vector<std::size_t>* index = nullptr);

}  // namespace castbench::filter
