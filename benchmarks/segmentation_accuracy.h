// Accuracy of the segmentation family (suite `segmentation`) against the generator's per-point
// `surface` labels, and on Fit4CAD's labelled CAD clouds.
//
// Scoring one segmentation (ScoreSegmentation): true surfaces with at least `min_points`
// points in the scan are scored. A true surface's match is the region of highest IoU
// |R & T| / |R | T| with it; it is recovered when that IoU >= 0.9. Counts:
//   over_segmented   true surfaces of which two or more regions each hold >= 10 % of its points
//   under_segmented  regions holding >= 10 % of each of two or more true surfaces
//   spurious         regions that are nobody's match, except planes whose majority is the
//                    background (label -1: the machine table is a plane like any other;
//                    counted as background_regions) and regions of the same primitive as
//                    their majority true surface with IoU >= 0.5 with it, that surface below
//                    min_points (small_surfaces: a small bore found); spurious_max_points
//                    their largest size
//   ari              the adjusted Rand index (Hubert & Arabie 1985) over all points, the
//                    unlabelled points (-1) one class on either side
// Primitive errors of every recovered surface (the fitted primitive of its match):
//   plane_deg        angle between normals;  plane_offset  |n . (p_true - p_fit)|; the
//                    angle's ratio to the normal's Cramer-Rao bound of the truth-labelled
//                    points at sigma = their RMS distance from the true plane, and that of
//                    their total least-squares plane (maximum and RMS over the planes)
//   cyl_deg, cyl_axis_mm, cyl_radius_mm   as CompareCylinders (cylinder_accuracy.h), with
//                    their ratios to the Cramer-Rao bound of the true points' projections onto
//                    the true cylinder at sigma = their RMS residual, and the same ratios of
//                    robust_least_squares on the truth-labelled points (`truth_ratio_*`);
//                    their maximum and their root mean square over the cylinders' three
//                    quantities. A ratio is one error over its standard deviation: an
//                    efficient fit gives an RMS of 1, while the maximum over a few dozen
//                    quantities runs to 2.5-3 by chance alone;
//   kind_errors      cylinders whose inner/outer differs from the truth; type_errors
//                    surfaces matched by a region of the other primitive type
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "algorithms/segment/segment.h"
#include "benchmarks/records.h"

namespace castbench::bench {

struct TruthPrimitive {
  int id = -1;  // label of its points
  bool cylinder = false, inner = false;
  Vec3 point = Vec3::Zero(), normal = Vec3::Zero(), axis = Vec3::Zero();
  double radius = 0;
};

struct LabelledCloud {
  std::string name;
  Points3 points;
  std::vector<int> labels;  // truth label per point, -1 background / unlabelled
  std::vector<TruthPrimitive> truth;
  Normals3 normals;  // oriented toward the camera of each point's view; empty: estimate
};

struct SurfaceScore {
  int id = -1;
  std::size_t points = 0;
  double iou = 0;
  int region = -1;
  bool recovered = false, type_ok = true, kind_ok = true;
  double angle_deg = 0, offset_mm = 0, radius_mm = 0;             // errors
  double ratio_angle = -1, ratio_offset = -1, ratio_radius = -1;  // error / CRB
  double truth_ratio_angle = -1, truth_ratio_offset = -1, truth_ratio_radius = -1;
};

struct SegmentationScore {
  int true_surfaces = 0, recovered = 0, over_segmented = 0, under_segmented = 0;
  int spurious = 0, background_regions = 0, small_surfaces = 0, kind_errors = 0, type_errors = 0;
  std::size_t spurious_max_points = 0;
  double ari = 0, iou_min = 1, iou_mean = 0;
  double plane_deg_max = 0, plane_offset_max = 0;
  double cyl_deg_max = 0, cyl_axis_max = 0, cyl_radius_max = 0;
  double ratio_max = 0, truth_ratio_max = 0;  // cylinders, over the three quantities
  double ratio_rms = 0, truth_ratio_rms = 0;  // the same, root mean square (0: none)
  // Plane normals: error / CRB (ratio_angle of their SurfaceScore), and of a total
  // least-squares plane of the truth-labelled points (truth_ratio_angle).
  double plane_ratio_max = 0, plane_ratio_rms = 0, plane_truth_ratio_rms = 0;
  std::vector<SurfaceScore> surfaces;
};

SegmentationScore ScoreSegmentation(const LabelledCloud& cloud, const segment::Result& result,
                                    std::size_t min_points = 2000, bool crb = true);

double AdjustedRandIndex(const std::vector<int>& a, const std::vector<int>& b);

// The casting scene (every view in base coordinates, then the splice) with these overrides.
std::vector<LabelledCloud> CastingClouds(
    const std::vector<std::pair<std::string, std::string>>& params, std::uint64_t seed,
    bool views = true, bool splice = true);
// paper-cylinders (arc_span, views) the same way.
std::vector<LabelledCloud> PaperCylinderClouds(
    const std::vector<std::pair<std::string, std::string>>& params, std::uint64_t seed);

Record SegmentationRecord(const std::string& method, const std::string& dataset, std::uint64_t seed,
                          long long instance, const segment::Result& result,
                          const SegmentationScore& score);

struct SegmentationSuiteOptions {
  std::vector<std::uint64_t> seeds = {1, 2};   // casting seeds (geometry and noise)
  std::vector<double> placements = {5};        // part placement on the table, mm
  std::vector<double> view_angles = {30, 45};  // degrees
  std::vector<double> noises = {0.02, 0.05};   // depth sigma, mm
  std::vector<double> spacings = {0.2};        // mm per pixel
  std::vector<int> samplings = {
      0};  // 0 lattice, 1 jittered, 2 line scanner (datasets _jittered, _line)
  std::vector<std::string> methods;  // empty: every registered method
  bool splice = true;
  std::size_t min_points = 2000;
  Shard shard;  // cases: the scenes (seed, placement, angle, noise, spacing, sampling)
};

std::vector<Record> RunSegmentationSuite(const SegmentationSuiteOptions& options,
                                         std::ostream* progress);

// --- Fit4CAD (../shared/data/fit4cad) ------------------------------------------------------

// Reads one Fit4CAD cloud with its per-point primitive labels and the planes and cylinders
// among its primitives. Throws datasets::FormatError naming the file for malformed input.
LabelledCloud ReadFit4Cad(const std::string& dir, const std::string& cloud);
std::vector<std::string> Fit4CadClouds(const std::string& dir);

// The options every method gets on a Fit4CAD cloud: the clouds are noise-free CAD samples,
// often coarser than their thin walls are thick (PC13: faces 1 mm apart, ~1 mm spacing), so
// the noise estimate is meaningless; the tolerance is 0.1 % of the bounding-box diagonal
// (relative tolerances as in Schnabel et al. 2007), the smallest region 1 % of the points.
segment::Options Fit4CadOptions(const LabelledCloud& cloud);

struct Fit4CadScore {
  int truth = 0, recovered = 0;  // planes and cylinders holding >= 2 % of the points
  int reported = 0, real = 0;    // regions reported (>= 2 %) and those matching a truth
  double recall = 0, precision = 0;
  double angle_deg_max = 0, radius_rel_max = 0;  // over the recovered ones
};
// A truth primitive is recovered by a region of the same type holding most of its points
// (IoU >= 0.5) with normal/axis within 0.5 degrees and radius within 0.5 %.
Fit4CadScore ScoreFit4Cad(const LabelledCloud& cloud, const segment::Result& result);

// Cases: the clouds in name order.
std::vector<Record> RunFit4CadSuite(const std::string& dir, const std::vector<std::string>& methods,
                                    std::ostream* progress, const Shard& shard = {});

}  // namespace castbench::bench
