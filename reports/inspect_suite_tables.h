// The `inspect` suite's table from its records (benchmarks/inspect_accuracy.h): per case
// (scene, views, tilt, sampling, robot, calibration, hole pipeline) and registration method,
// over its runs (seeds): holes found, duplicates and spurious ones, the base-frame centre
// error against the placement limit, hole-to-hole distances, and whether the reported
// covariance is calibrated (the runs' mean NEES with its 95 % interval; 1 when calibrated).
#pragma once

#include <string>
#include <vector>

#include "benchmarks/records.h"

namespace castbench::reports {

std::string InspectSuiteSection(const std::vector<bench::Record>& records);

}  // namespace castbench::reports
