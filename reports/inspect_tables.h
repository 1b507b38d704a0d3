// Table 1 (section 4.1, "positioning accuracy") by simulation, end to end: a calibration
// session -> the hand-eye by `ml` and the tool by pivot calibration -> the specimen scanned
// from robot poses with the robot's accuracy and repeatability -> `inspect` -> base-frame hole
// centres against the truth and against the paper's "theoretical value" (the tool centre the
// robot's forward kinematics reports when the probe is at the hole). Also an error budget by
// Monte Carlo, the paper's repeatability study (4 features, 9 measurements each) and the
// path saving of the plans inspect makes on the casting.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reports/figures.h"

namespace castbench::reports {

struct Table1Options {
  std::uint64_t seed = 1;
  int budget_runs = 200;  // Monte Carlo runs per budget row
  int pool = 6;           // distinct scan sets the budget cycles through (scans are costly)
  int threads = 0;
};

// With `figures`, also the per-hole deviations beside the published ones, the error budget and
// the casting's inspection path.
std::string PaperTable1Section(const Table1Options& options = {},
                               std::vector<Figure>* figures = nullptr);

}  // namespace castbench::reports
