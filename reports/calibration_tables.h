// The hand-eye family's tables from `calibration` suite records
// (benchmarks/calibration_accuracy.h): per cell (views, pixel noise, robot noise) and method
// the RMS errors of T_flange_camera, their ratio to the Cramer-Rao bound, the worst rotation
// error and the failures; then the targets, measured.
#pragma once

#include <string>
#include <vector>

#include "benchmarks/records.h"

namespace castbench::reports {

std::string CalibrationSection(const std::vector<bench::Record>& records);

// SVG: RMS translation error of T_flange_camera (log scale) against pixel noise, one line per
// hand-eye method, at the given views and robot noise (the records' cells that match).
std::string CalibrationErrorPlotSvg(const std::vector<bench::Record>& records, int views = 15,
                                    double robot_sigma_mm = 0.06);

}  // namespace castbench::reports
