// The cylinder family's tables: the paper's Table 2 (section 4.1, "Fit the cylindrical size")
// regenerated, and a summary of the cylinder_arcs accuracy records.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "benchmarks/records.h"

namespace castbench::reports {

struct Table2Options {
  int points = 20000;         // per scan
  double sigma = 0.05;        // mm, isotropic
  double outliers = 0;        // fraction, the main table: the paper removed outliers first
  double robustness_outliers = 0.01;  // a second summary with this fraction; <= 0: none
  double arc_deg = 100;       // the arc one view sees
  double length = 80;         // mm along the axis, centred on the theoretical axis point
  std::uint64_t seed = 2022;
};

// Markdown section: five synthetic scans of the paper's theoretical cylinder, every
// registered method's fit, the paper's published fits beside.
std::string PaperTable2Section(const Table2Options& options = {});

// Markdown: per (method, arc) RMS error-to-Cramer-Rao ratios and failures, from
// cylinder_arcs records.
std::string CylinderArcsSection(const std::vector<bench::Record>& records);

}  // namespace castbench::reports
