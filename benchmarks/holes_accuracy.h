// Accuracy runs of the hole pipeline (suite `holes`): generated paper-specimen plates (the
// full-size specimen and a sweep of spacing 0.1-0.3 mm x noise 0.01-0.05 mm with 0.3 %
// outliers on smaller scans covering the 3 x 3 hole pattern), every boundary method. One
// record per (boundary method, configuration, instance).
//
// Metrics (mm, degrees):
//   expected / found / matched / missed / false_holes   holes entirely in view vs reported
//   center_err_mean/max      |found centre - true centre| (centre on the entry face)
//   diam_err_mean/max        |corrected diameter - true|;  diam_bias_raw  mean signed error of
//                            the plain fit;  bias_fraction  mean (r_plain - r_true) / h_local
//   axis_deg_max             angle between found and true axis (signed: axes must agree)
//   kcr_center / kcr_diam    Cramer-Rao (KCR) standard deviations per hole from its rim points'
//                            directions and their measured radial scatter; ratio_* = error /
//                            bound, mean over the holes
//   boundary_precision/recall/f1   against the `boundary` labels, every point scored (the
//                            table's and the image edge's borders count as false);
//                            boundary_*_part  the ScoredForBoundary points only;
//                            boundary_points
//   seconds_*                stage times
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "algorithms/holes/holes.h"
#include "benchmarks/records.h"

namespace castbench::bench {

struct PlateSpec {
  double spacing = 0.15, noise = 0.02, outliers = 1e-4;
  double multipath = 2;             // clusters of spurious points per hole per scan
  int width = 1280, height = 1024;  // pixels
  int holes = 9;
  double hole_diameter = 8;  // mm
  std::uint64_t seed = 1;
};

struct TruthHole {
  Vec3 center = Vec3::Zero(), axis = Vec3::UnitZ();
  double diameter = 0;
};

struct PlateScan {
  Points3 points;
  std::vector<int> surface, boundary;
  std::vector<std::uint8_t> scored;  // ScoredForBoundary
  std::vector<TruthHole> truth;
  Vec3 camera = Vec3::Zero();  // camera position, base coordinates
};

// The paper-specimen scene with these parameters, spliced (base coordinates, with labels).
PlateScan GeneratePlate(const PlateSpec& spec);

// Where the boundary labels mean something: points of the part (surface >= 0) at least
// 2 alpha / spacing + 1 pixels from their image's edge. The labels mark the part's face borders
// (hole rims, plate edges); they say nothing of where the sampled patch ends at the image's
// edge (the sweep plates are cut by it), nor of the background's patch (the table seen through
// a hole or beside the plate) or artefacts, and every method marks those borders.
std::vector<std::uint8_t> ScoredForBoundary(const std::vector<std::int32_t>& surface,
                                            const std::vector<std::int32_t>& frame, double spacing,
                                            double alpha = 1.0);

// The image size covering the 3 x 3 hole pattern (about 112 x 88 mm) at `spacing`.
PlateSpec SweepPlate(double spacing, double noise, double outliers, std::uint64_t seed);

struct HoleMatch {
  int truth = -1, found = -1;
  double center_err = 0, diameter_err = 0, diameter_err_raw = 0, axis_deg = 0;
  double bias_fraction = 0;
  double kcr_center = -1, kcr_diameter = -1;  // standard deviations, mm
};

struct HoleEvaluation {
  int expected = 0, found = 0, matched = 0, missed = 0, false_holes = 0;
  std::vector<HoleMatch> matches;
  double center_err_mean = 0, center_err_max = 0, diam_err_mean = 0, diam_err_max = 0;
  double diam_bias_raw = 0, bias_fraction = 0, axis_deg_max = 0;
  double ratio_center = 0, ratio_diameter = 0;
  double precision = 0, recall = 0, f1 = 0;                 // every point scored (background as 0)
  double precision_part = 0, recall_part = 0, f1_part = 0;  // part points only
};

HoleEvaluation EvaluateHoles(const PlateScan& scan, const holes::Result& result);

struct HolesSuiteOptions {
  std::vector<double> spacings = {0.1, 0.2, 0.3};
  std::vector<double> noises = {0.01, 0.03, 0.05};
  std::vector<double> hole_diameters = {8};  // sweep plates (the specimen keeps 8 mm)
  double outliers = 0.003;
  bool specimen = true;              // also the full-size default specimen
  std::vector<std::string> methods;  // boundary methods; empty: every registered one
  int instances = 1;
  std::uint64_t seed = 1;
  std::size_t paper_max_points = 400000;  // paper_rolling_circle is O(k^2): skip bigger clouds
  Shard shard;                            // cases: the scans (specimen and plates)
};

Record HolesRecord(const std::string& method, const std::string& dataset, std::uint64_t seed,
                   long long instance, const PlateScan& scan, const holes::Result& result,
                   double seconds);

std::vector<Record> RunHolesSuite(const HolesSuiteOptions& options, std::ostream* progress);

}  // namespace castbench::bench
