// The boundary family (paper section 2.1, formulas 3-4; DESIGN.md "One method family"): which
// points of a surface sampling lie on its border (hole rims, face borders). Every method
// takes unit normals (zero for a point without a tangent plane, which is never a boundary
// point) and works on tangent-plane projections. Methods:
//   paper_rolling_circle  the paper's test as written, O(k^2) per point (see its header)
//   sweep_rolling_circle  ours: the same answer, by an exact sector prefilter and an angular
//                         sweep of blocked circle-centre intervals, O(k log k), threads
//   sweep_rolling_band    ours: the rolling circle's points plus those an empty alpha-disc
//                         passes within a clearance of (0.75 local gap): the border band
//   pcl_angle             pcl::BoundaryEstimation (largest angular gap > threshold)
//   cgal_alpha_shape      CGAL Alpha_shape_2 (alpha = squared radius) per 10 mm tile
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

namespace castbench::boundary {

struct Options {
  double alpha = 1.0;  // rolling-circle radius, mm (paper: 1 mm)
  int threads = 0;     // 0: hardware concurrency; results do not depend on it
  double pcl_angle_threshold = 1.5707963267948966;  // rad; PCL's default pi/2
  int pcl_k = 30;                                   // pcl_angle: neighbours
  double tile = 10;                                 // cgal_alpha_shape: tile edge, mm
  double tile_normal_deg = 30;  // cgal_alpha_shape: normal cone of one projection
  // sweep_rolling_band: clearance, mm; <= 0: band_spacings x the local spacing h (the median
  // nearest-neighbour distance over about 1.5 mm about the point: a scene's faces may be
  // sampled unevenly, and a rim's depth behind its edge, in its face's spacings, is then the
  // same on every face), and per point also band_spacings x the local gap across the
  // sampling's rows where that exceeds 1.25 h (in the tangent plane, the nearest neighbour
  // more than 60 degrees off the direction of the nearest, within min(alpha, 4 h); the median
  // of three points per alpha/2 cell; marks 2). A lattice seen head-on has gap h; a steep view
  // or a line scanner spreads its rows apart, and rim samples sit back from the edge by up to
  // that gap.
  double band = 0;
  // sweep_rolling_band: clearance in point spacings. 0.75 maximised the mean F1 (part, away
  // from the image edge) over the specimen and nine sweep plates of seed 1 among 0.5, 0.6,
  // 0.75, 0.9, 1 (0.927 0.943 0.955 0.906 0.828; pcl_angle 0.926), and again on seed 7.
  double band_spacings = 0.75;
  // sweep_rolling_band: the cloud's point spacing, mm, when the caller has it (the hole
  // pipeline estimates it once); <= 0: spatial::EstimateSpacing of the points. It starts the
  // local spacing's search, and stands in where no neighbour lies within 12 times it.
  double spacing = 0;
  // Same-surface test (paper_rolling_circle, sweep_rolling_circle, sweep_rolling_band): a
  // neighbour q of p counts only if it lies near p's tangent plane, |n.(q - p)| <=
  // tan(same_surface_deg) t + same_surface_tolerance, t its tangential distance. Across a
  // crease (a face and the bore wall below its rim, seen in an oblique view) the wall's
  // samples project onto the rim and would block every disc there. 0 (the default here): off,
  // every neighbour counts, as in the paper. The hole pipeline turns it on (20 degrees, 4
  // noise sigmas): a curved face of radius R rises only t / 2R over t.
  double same_surface_deg = 0;
  double same_surface_tolerance = 0;  // mm
  // The normals method (algorithms/normals) for TangentNormals(); the detectors take normals.
  std::string normals = "pca_cells";
  // The rolling-circle methods (paper_rolling_circle, sweep_rolling_circle,
  // sweep_rolling_band): only the points with (*decide)[i] != 0 are tested (the rest are marked
  // 0, but still block discs); nullptr: every point. pcl_angle and cgal_alpha_shape test every
  // point. One entry per point.
  const std::vector<std::uint8_t>* decide = nullptr;
  // The rolling-circle sweeps: a grid of the very points passed (spatial::Grid::points()) that
  // the prefilter may take its thinned samples from when its cell lies between alpha / 8 and
  // alpha / 4, instead of building one (the hole pipeline passes its grid of cell 3 h);
  // otherwise one of cell alpha / 4 is built where the cloud is dense. The marks are the same.
  const spatial::Grid* thin_grid = nullptr;
  bool IsValid(std::string* why) const;
};

struct Summary {
  Termination termination = Termination::kNotRun;
  std::string message;
  std::size_t boundary = 0;  // points marked
  std::size_t tested = 0;    // sweep: points that needed the full test (prefilter failed)
};

struct Result {
  // One per point, valid iff IsUsable(termination): 0 interior, 1 boundary; sweep_rolling_band
  // marks 2 the points that only its local band (wider than the global one) reaches.
  std::vector<std::uint8_t> boundary;
  Summary summary;
};

class Detector {
 public:
  virtual ~Detector() = default;
  // const and thread-safe; never throws, reports failure in the summary. `normals` has one
  // entry per point.
  [[nodiscard]] virtual Result Detect(const Points3& points, const Normals3& normals,
                                      const Options& options) const = 0;
};

const Registry<Detector>& Detectors();

// Tangent-plane normals for the boundary test: the normals family's pca_cells (PCA of the
// points in the 3 x 3 x 3 block of grid cells, edge `cell`, default 3 point spacings, around
// each point's cell), with its old sign rule: toward `viewpoint` if given, else the largest
// component positive; zero for a degenerate block. Same as normals::CellNormals.
Normals3 EstimateTangentNormals(const Points3& points, double cell = 0, int threads = 0,
                                std::optional<Vec3> viewpoint = std::nullopt);
// The normals of the method named by options.normals (default cell and k), on options.threads,
// oriented toward `viewpoint` if given; zero where a point has none. Throws UnknownNameError
// for an unknown name; the normals method's termination in *termination if given.
Normals3 TangentNormals(const Points3& points, const Options& options,
                        std::optional<Vec3> viewpoint = std::nullopt,
                        Termination* termination = nullptr);

// Checks options, sizes and finiteness; on failure fills `failed`.
bool CheckInput(const Points3& points, const Normals3& normals, const Options& options,
                Result* failed);
void Finish(Result* r);

// Against the generator's boundary labels; with `scored`, only the points where it is non-zero
// count (see ScoredForBoundary in benchmarks/holes_accuracy.h: the part's points away from
// the image edge, where the labels mean something).
struct Metrics {
  double precision = 0, recall = 0, f1 = 0;
  std::size_t true_positive = 0, detected = 0, labelled = 0;
};
Metrics Evaluate(const std::vector<std::uint8_t>& detected, const std::vector<int>& labels,
                 const std::vector<std::uint8_t>* scored = nullptr);

}  // namespace castbench::boundary
