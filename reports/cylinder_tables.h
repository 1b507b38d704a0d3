// The cylinder family's tables: the paper's Table 2 (section 4.1, "Fit the cylindrical size")
// regenerated, and a summary of the cylinder_arcs accuracy records.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "benchmarks/records.h"
#include "reports/figures.h"

namespace castbench::reports {

struct Table2Options {
  int points = 20000;                 // per scan, by a fixed stride over the camera's points
  double outliers = 0;                // the main table: the paper removed outliers first
  double robustness_outliers = 0.01;  // a second summary: the camera's outlier rate, outliers
                                      // kept; <= 0: none
  std::uint64_t seed = 2022;          // the scene's seed (noise and artefacts)
};

// Markdown section: the five scans of the scanner-model scene paper-cylinders, every
// registered method's fit, the paper's published fits beside.
// With `figures`, also the five scans in cross-section with the theoretical circle (Figure 8)
// and each method's axis-angle and radius errors per scan beside the published fits'.
std::string PaperTable2Section(const Table2Options& options = {},
                               std::vector<Figure>* figures = nullptr);

// Markdown section: Table 2 from automatic segmentation. Each whole scan of paper-cylinders
// (every valid point: the cylinder, the table behind it, outliers) is segmented by every
// segmentation method without labels; the largest cylinder region is the fit, printed beside
// the truth-label row (robust_least_squares on the points the truth labels put on the
// cylinder). The casting's cylinders follow: per cylinder with >= 2000 points in a view, the
// default method's match against the truth-label fit.
std::string Table2SegmentationSection(std::uint64_t seed = 2022);

// Markdown: per (method, arc) RMS error-to-Cramer-Rao ratios and failures, from
// cylinder_arcs records.
// With `figures`, also the axis-angle and radius errors against the noise per method (RMS over
// instances, half-cylinder arcs, no outliers).
std::string CylinderArcsSection(const std::vector<bench::Record>& records,
                                std::vector<Figure>* figures = nullptr);

}  // namespace castbench::reports
